#include "tagmesh/landmarks/CentreLineAlignment.h"

#include "tagmesh/landmarks/PlaneCut.h"

#include <Eigen/Dense>

#include <cmath>

namespace tagmesh {

SliceAlignment shiftsToCentreLine(const std::vector<SliceContours>& slices, int minSlices, double huberMm)
{
  SliceAlignment out;
  out.method = "centre line";
  std::vector<int> sa;
  for (std::size_t i = 0; i < slices.size(); ++i) {
    out.shifts.push_back({slices[i].slice, Eigen::Vector3d::Zero(), 0});
    if (slices[i].role == SliceRole::SA && (slices[i].endo.rows() >= 3 || slices[i].epi.rows() >= 3))
      sa.push_back(static_cast<int>(i));
  }
  if (static_cast<int>(sa.size()) < minSlices) {
    out.skipped = std::to_string(sa.size()) + " SA slices; a centre line needs " + std::to_string(minSlices);
    return out;
  }
  // Centres against their level along the stack's normal: c(z) = a + b z.
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (int i : sa)
    n += slices[i].normal.dot(slices[sa[0]].normal) >= 0 ? slices[i].normal : Eigen::Vector3d(-slices[i].normal);
  n.normalize();
  const Eigen::Index m = static_cast<Eigen::Index>(sa.size());
  Eigen::MatrixX3d C(m, 3);
  Eigen::MatrixX2d A(m, 2);
  for (Eigen::Index k = 0; k < m; ++k) {
    const SliceContours& s = slices[sa[k]];
    C.row(k) = loopCentroid(s.endo.rows() >= 3 ? s.endo : s.epi).transpose();
    A(k, 0) = 1;
    A(k, 1) = C.row(k).dot(n);
  }
  Eigen::VectorXd w = Eigen::VectorXd::Ones(m);
  Eigen::MatrixX3d R(m, 3);
  for (int round = 0; round < 5; ++round) {
    const Eigen::MatrixX2d WA = w.asDiagonal() * A;
    const Eigen::Matrix<double, 2, 3> line = (A.transpose() * WA).ldlt().solve(WA.transpose() * C);
    R = A * line - C; // centre to line, per slice
    for (Eigen::Index k = 0; k < m; ++k) {
      const double d = R.row(k).norm();
      w(k) = d > huberMm ? huberMm / d : 1.0;
    }
  }
  double before = 0, after = 0;
  for (Eigen::Index k = 0; k < m; ++k) {
    const Eigen::Vector3d ni = slices[sa[k]].normal.normalized();
    const Eigen::Vector3d r = R.row(k).transpose();
    const Eigen::Vector3d shift = r - r.dot(ni) * ni; // in the slice's plane
    out.shifts[static_cast<std::size_t>(sa[k])].shift = shift;
    before += r.squaredNorm();
    after += (r - shift).squaredNorm();
  }
  out.rmsBefore = std::sqrt(before / static_cast<double>(m));
  out.rmsAfter = std::sqrt(after / static_cast<double>(m));
  return out;
}

} // namespace tagmesh
