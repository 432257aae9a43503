#pragma once
// The left ventricle's own frame, found the same way on the image contours and on the
// generic model so that their planes and landmarks can be matched: the long axis (unit,
// apex to base), the base point (where the axis meets the base plane), the base-to-apex
// length, and a reference direction perpendicular to the axis from which contour sampling
// starts (angle 0; angles grow counter-clockwise seen from the base).
#include "tagmesh/landmarks/SliceContours.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <vector>

namespace tagmesh {

struct LVFrame {
  Eigen::Vector3d base = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();      ///< apex -> base
  Eigen::Vector3d reference = Eigen::Vector3d::UnitX(); ///< perpendicular to axis
  double length = 0;                                   ///< base to apex, mm
  bool lengthKnown = false;  ///< false: single slice without long-axis contours

  Eigen::Vector3d side() const { return axis.cross(reference); } ///< angle 90 degrees
  Eigen::Vector3d apex() const { return base - length * axis; }
  /// Coordinates (along reference, along side, along axis) of x relative to the base point.
  Eigen::Vector3d local(const Eigen::Vector3d& x) const;
  Eigen::Vector3d fromLocal(const Eigen::Vector3d& c) const;
};

/// `hint` projected perpendicular to `axis` (unit); when nearly parallel, the first of the
/// coordinate axes x, y that is not.
Eigen::Vector3d perpendicularReference(const Eigen::Vector3d& axis, const Eigen::Vector3d& hint);

/// Frame of the image contours of one frame. Axis: line through the short-axis contour
/// centres (one slice: its normal), apex where the long-axis epicardium reaches farthest, or,
/// without long-axis contours, the usual anatomical orientation (apex anterior-inferior-left
/// in LPS) when the axis runs within 60 degrees of it, else where the cavity shrinks. Base: the long-axis curve ends, else the
/// most basal short-axis slice. Apex: the long-axis epicardium's tip, else one slice gap
/// beyond the most apical short-axis slice. Reference: `reference` (patient direction) or
/// patient +x (left), projected perpendicular to the axis.
LVFrame imageLVFrame(const std::vector<SliceContours>& slices, const std::optional<Eigen::Vector3d>& reference = {});

/// Frame of a closed myocardial surface (endo and epi joined at the base), no labels needed:
/// of the principal axes of the vertices, the one along which cuts show the cavity (two
/// nested loops) at most levels; towards the base the cavity widens; the axis is refined
/// through the cavity centres; the base point is where the axis meets the highest cut that
/// still shows the cavity (above it lies the base rim), the apex the apical-most vertex level. Reference: `reference` (model direction) or model
/// +x, projected. Throws Error for an empty mesh or one whose cuts show no cavity.
LVFrame modelLVFrame(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                     const std::optional<Eigen::Vector3d>& reference = {});

} // namespace tagmesh
