#include "tagmesh/segmentation/LVAxis.h"

#include <Eigen/Eigenvalues>

namespace tagmesh {

Eigen::Vector3d anatomicalApexDirection() { return Eigen::Vector3d(1, -1, -1).normalized(); }

std::optional<LVAxis> lvAxisFromShortAxis(const std::vector<Eigen::Vector3d>& centres,
                                          const std::vector<double>& areas, const Eigen::Vector3d& saNormal)
{
  if (centres.empty())
    return std::nullopt;
  LVAxis out;
  if (centres.size() == 1) {
    // One slice gives no line; the long axis runs near the short-axis normal (the planes are
    // prescribed so), and one centre gives no shrinking cavity to orient it: anatomy does.
    out.point = centres[0];
    out.towardsApex = saNormal.normalized();
    if (out.towardsApex.dot(anatomicalApexDirection()) < 0)
      out.towardsApex = -out.towardsApex;
    return out;
  }
  for (const Eigen::Vector3d& x : centres)
    out.point += x / static_cast<double>(centres.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& x : centres)
    cov += (x - out.point) * (x - out.point).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  out.towardsApex = eig.eigenvectors().col(2);
  double corr = 0; // towards the apex the cavity shrinks
  for (std::size_t k = 0; k < centres.size(); ++k)
    corr += (centres[k] - out.point).dot(out.towardsApex) * areas[k];
  if (corr > 0)
    out.towardsApex = -out.towardsApex;
  return out;
}

} // namespace tagmesh
