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
/// Three or more: their principal line through their mean; one or two: the slices' normal
/// through it. It points to the apex's side (anatomicalApexDirection) when it runs within 60
/// degrees of it, else where the cavity shrinks. None: nothing.
std::optional<LVAxis> lvAxisFromShortAxis(const std::vector<Eigen::Vector3d>& centres,
                                          const std::vector<double>& areas, const Eigen::Vector3d& saNormal);

} // namespace tagmesh
