#pragma once
// The contours of one frame grouped by slice, as the landmark steps use them: per slice its
// plane (fitted to the points), its role, and its endo/epi polylines in patient mm. Short-
// axis contours are closed loops; long-axis contours are open curves from base to base
// (rows that start anywhere along the curve are rotated so that its widest step, the
// opening at the base, is between its ends).
#include "tagmesh/segmentation/ContourTable.h"
#include "tagmesh/segmentation/StudyManifest.h"

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace tagmesh {

struct SliceContours {
  std::string slice;
  SliceRole role = SliceRole::SA;
  Eigen::Vector3d planePoint = Eigen::Vector3d::Zero(); ///< centroid of the slice's points
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();    ///< unit, sign arbitrary
  Eigen::MatrixX3d endo, epi;                           ///< in index order; empty when absent
  Eigen::VectorXd endoWeight, epiWeight; ///< each point's weight (ContourPoint::weight), same rows; empty: all 1
  bool closed() const { return role == SliceRole::SA; }
};

/// Whether any of `slices` is long-axis (only LA contours mark the base and the apex).
bool hasLongAxis(const std::vector<SliceContours>& slices);

/// The slices of `frame`, in order of first appearance. Roles: `roles` where given (slice
/// name -> role), else the largest group of parallel planes (within 20 degrees) is
/// short-axis and the rest long-axis. Throws Error naming the slice and label for a contour
/// of fewer than 3 points, a label other than endo/epi, repeated indices, non-finite
/// coordinates, a slice whose points do not lie in a plane (1 mm), or no contour at `frame`.
std::vector<SliceContours> groupSliceContours(const std::vector<ContourPoint>& points, int frame,
                                              const std::map<std::string, SliceRole>& roles = {});

} // namespace tagmesh
