#include "tagmesh/deformation/TetMeshing.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace tagmesh {

TetQuality tetQuality(const TetMesh& m)
{
  TetQuality q;
  q.minDihedralDeg = 180;
  double sum = 0;
  for (Eigen::Index t = 0; t < m.T.rows(); ++t) {
    Eigen::Vector3d p[4];
    for (int k = 0; k < 4; ++k)
      p[k] = m.V.row(m.T(t, k)).transpose();
    const double vol = (p[1] - p[0]).dot((p[2] - p[0]).cross(p[3] - p[0])) / 6.0;
    q.volume += vol;
    q.inverted += vol <= 0;
    // Dihedral angle at edge (i, j): between the faces (i, j, k) and (i, j, l).
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        int k = 0;
        while (k == i || k == j)
          ++k;
        int l = 6 - i - j - k;
        const Eigen::Vector3d e = (p[j] - p[i]).normalized();
        Eigen::Vector3d a = p[k] - p[i], b = p[l] - p[i];
        a -= a.dot(e) * e;
        b -= b.dot(e) * e;
        const double angle = std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
        q.minDihedralDeg = std::min(q.minDihedralDeg, angle);
        q.maxDihedralDeg = std::max(q.maxDihedralDeg, angle);
      }
    // Circumradius: centre c with |c - p_i| equal, from 2 (p_i - p_0) . c = |p_i|^2 - |p_0|^2.
    Eigen::Matrix3d A;
    Eigen::Vector3d rhs;
    for (int i = 1; i < 4; ++i) {
      A.row(i - 1) = 2 * (p[i] - p[0]).transpose();
      rhs[i - 1] = p[i].squaredNorm() - p[0].squaredNorm();
    }
    const Eigen::Vector3d c = A.fullPivLu().solve(rhs);
    double shortest = 1e300;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        shortest = std::min(shortest, (p[i] - p[j]).norm());
    const double ratio = (c - p[0]).norm() / shortest;
    q.maxRadiusEdgeRatio = std::max(q.maxRadiusEdgeRatio, ratio);
    sum += ratio;
  }
  q.meanRadiusEdgeRatio = m.T.rows() ? sum / m.T.rows() : 0;
  return q;
}

} // namespace tagmesh
