#pragma once
// The LV long axis of one frame, from the cavity centres of its short-axis contours: the
// line the long-axis slices are searched along.
#include <Eigen/Core>

#include <optional>
#include <vector>

namespace tagmesh {

struct LVAxis {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();       ///< patient mm, on the axis
  Eigen::Vector3d towardsApex = Eigen::Vector3d::UnitZ(); ///< unit
};

/// The apex's side in patient coordinates (DICOM LPS): the LV apex points to the patient's
/// left, anterior and inferior, i.e. along +x, -y, -z.
Eigen::Vector3d anatomicalApexDirection();

/// The axis through short-axis cavity centres (patient mm) whose cavity areas are `areas`.
/// Two or more: their principal line, pointing where the cavity shrinks. One: the slice's
/// normal through it, pointing to the apex's side. None: nothing.
std::optional<LVAxis> lvAxisFromShortAxis(const std::vector<Eigen::Vector3d>& centres,
                                          const std::vector<double>& areas, const Eigen::Vector3d& saNormal);

} // namespace tagmesh
