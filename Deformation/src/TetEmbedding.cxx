#include "tagmesh/deformation/TetEmbedding.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace tagmesh {

std::vector<TetPoint> embedInTets(const TetMesh& m, const Eigen::MatrixX3d& P, double tol)
{
  // Per tet: inverse of [v1 - v0, v2 - v0, v3 - v0] and a bounding box, for a direct test.
  const Eigen::Index nt = m.T.rows();
  std::vector<Eigen::Matrix3d> inv(nt);
  std::vector<Eigen::Vector3d> lo(nt), hi(nt);
  for (Eigen::Index t = 0; t < nt; ++t) {
    const Eigen::Vector3d v0 = m.V.row(m.T(t, 0));
    Eigen::Matrix3d A;
    for (int k = 1; k < 4; ++k)
      A.col(k - 1) = m.V.row(m.T(t, k)).transpose() - v0;
    inv[t] = A.inverse();
    lo[t] = hi[t] = v0;
    for (int k = 1; k < 4; ++k) {
      lo[t] = lo[t].cwiseMin(m.V.row(m.T(t, k)).transpose());
      hi[t] = hi[t].cwiseMax(m.V.row(m.T(t, k)).transpose());
    }
  }
  std::vector<TetPoint> out(P.rows());
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const Eigen::Vector3d x = P.row(i).transpose();
    double nearest = 1e300;
    for (Eigen::Index t = 0; t < nt && out[i].tet < 0; ++t) {
      const double boxGap = (lo[t] - x).cwiseMax(x - hi[t]).cwiseMax(0.0).norm();
      nearest = std::min(nearest, boxGap);
      if (boxGap > 0)
        continue;
      const Eigen::Vector3d b = inv[t] * (x - m.V.row(m.T(t, 0)).transpose());
      const double b0 = 1 - b.sum();
      if (b.minCoeff() >= -tol && b0 >= -tol) {
        out[i].tet = static_cast<int>(t);
        out[i].bary << b0, b.x(), b.y(), b.z();
      }
    }
    if (out[i].tet < 0) {
      // Distance to the nearest node, a bound good enough to report how far out a point is.
      double d = 1e300;
      for (Eigen::Index v = 0; v < m.V.rows(); ++v)
        d = std::min(d, (m.V.row(v).transpose() - x).norm());
      out[i].outside = d;
    }
  }
  return out;
}

} // namespace tagmesh
