#include "tagmesh/segmentation/LVAxis.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace tagmesh {

Eigen::Vector3d anatomicalApexDirection() { return Eigen::Vector3d(1, -1, -1).normalized(); }

namespace {

// Points `out.towardsApex` to the apex's side. Anatomy decides when the axis runs within 60
// degrees of the usual apex direction: the cavity-area cue flipped two-slice phantom studies
// whose basal slice cuts the narrowing at the annulus (its cavity smaller than the next
// slice's), and the long-axis views were then searched upside down, beyond the base.
void orientTowardsApex(LVAxis& out, const std::vector<Eigen::Vector3d>& centres, const std::vector<double>& areas)
{
  const double anatomy = out.towardsApex.dot(anatomicalApexDirection());
  if (std::abs(anatomy) >= 0.5 || centres.size() < 2) {
    if (anatomy < 0)
      out.towardsApex = -out.towardsApex;
    return;
  }
  double corr = 0; // towards the apex the cavity shrinks
  for (std::size_t k = 0; k < centres.size(); ++k)
    corr += (centres[k] - out.point).dot(out.towardsApex) * areas[k];
  if (corr > 0)
    out.towardsApex = -out.towardsApex;
}

} // namespace

std::optional<LVAxis> lvAxisFromShortAxis(const std::vector<Eigen::Vector3d>& centres,
                                          const std::vector<double>& areas, const Eigen::Vector3d& saNormal)
{
  if (centres.empty())
    return std::nullopt;
  LVAxis out;
  for (const Eigen::Vector3d& x : centres)
    out.point += x / static_cast<double>(centres.size());
  if (centres.size() <= 2) {
    // One slice gives no line. Two give one, but each slice is its own breath-hold: a 3 mm
    // shift between slices 10 mm apart tilts it 17 degrees. The short-axis planes are
    // prescribed across the LV axis, so their normal is the better axis.
    out.towardsApex = saNormal.normalized();
  } else {
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& x : centres)
      cov += (x - out.point) * (x - out.point).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    out.towardsApex = eig.eigenvectors().col(2);
  }
  orientTowardsApex(out, centres, areas);
  return out;
}

} // namespace tagmesh
