#pragma once
// Beyond the most apical short-axis slice only the long-axis curves describe the ventricle,
// and between their planes a fit keeps the generic model's cross-section. Apical rings give
// those levels a contour each: the plane perpendicular to the LV axis cuts every long-axis
// curve of a wall twice (one point on either side of the apex); the ring is the curve
// r(theta) = a0 + a1 cos 2theta + b1 sin 2theta about the centre those crossings imply, an
// ellipse-like loop through them (exactly through four on two perpendicular planes).
#include "tagmesh/landmarks/LVFrame.h"
#include "tagmesh/landmarks/SliceContours.h"

#include <vector>

namespace tagmesh {

struct ApicalRingOptions {
  double spacing = 5.0;    ///< mm between ring levels, from the last short-axis slice
  double apexMargin = 3.0; ///< mm; no ring closer to the apex (the cut there is a point)
  int samples = 72;        ///< points per ring
};

/// Closed rings (role SA, names "ring1", "ring2", ...) between the most apical short-axis
/// slice and the apex, each wall only where at least two long-axis slices cross that level
/// twice. Empty without long-axis curves or short-axis slices.
std::vector<SliceContours> apicalRings(const std::vector<SliceContours>& slices, const LVFrame& frame,
                                       const ApicalRingOptions& options = {});

} // namespace tagmesh
