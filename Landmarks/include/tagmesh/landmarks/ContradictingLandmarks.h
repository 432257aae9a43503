#pragma once
// Where a short-axis and a long-axis contour cross, both give landmarks; with dense sampling
// two of them can land a fraction of a millimetre apart on the model while their image
// points, sampled independently along two contours, lie millimetres apart. A fit that meets
// both must tear the surface between them (a spike). Such a pair contradicts itself: its
// model points are closer than `spacing` (the model's edge length), and its image points'
// distance differs from the model points' distance (times the image/model scale) by more
// than the larger of that distance and half the spacing. The later landmark of each such pair
// is left out, the earlier kept (short-axis landmarks come first).
#include "tagmesh/segmentation/LandmarkTable.h"

#include <cstddef>
#include <vector>

namespace tagmesh {

struct Contradiction {
  std::size_t dropped = 0; ///< index of the landmark left out
  std::size_t kept = 0;    ///< index of the one it contradicts
  double modelDistance = 0, imageDistance = 0; ///< mm
};

/// The contradicting pairs among `pairs` (each landmark left out at most once). Throws Error
/// for a spacing that is not positive.
std::vector<Contradiction> contradictingLandmarks(const std::vector<LandmarkPair>& pairs, double spacing);

} // namespace tagmesh
