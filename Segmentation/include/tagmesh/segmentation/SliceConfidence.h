#pragma once
// How sure the segmentation is of each short-axis slice, from what a reader checks by eye:
// the blood/wall contrast at the contours, their shape, the slice's place on the LV centre
// line of the others, its wall and size against its neighbours, and smooth change through the
// cycle. Each term lies in [0, 1] (1: nothing wrong seen); the confidence is the smallest.
#include "tagmesh/segmentation/ShortAxisBoundary.h"
#include "tagmesh/segmentation/SliceGeometry.h"

#include <vector>

namespace tagmesh {

struct SliceConfidence {
  double contrast = 1;   ///< blood against wall: (blood - wall) / blood, 0 at 0.1, 1 from 0.3
  double shape = 1;      ///< endocardial roundness and even wall thickness around the slice
  double centreLine = 1; ///< distance from the line through the other slices' cavity centres
  double neighbours = 1; ///< wall thickness against the others; epicardial area, and a cavity larger than both, against the nearest two
  double temporal = 1;   ///< epicardial area from frame to frame (the wall keeps its volume)
  double value() const;  ///< the smallest term
  const char* weakest() const; ///< the name of the smallest term
};

/// One short-axis slice's contours through the cycle; `kept[f]` false where a frame was left
/// out (its boundary is ignored).
struct SliceContoursOverCycle {
  SliceGeometry geometry;
  std::vector<ShortAxisBoundary> frames;
  std::vector<bool> kept;
};

/// A slice whose confidence is below this is named as unsure.
constexpr double kLowConfidence = 0.5;

/// 0 at `zeroAt`, 1 at `oneAt`, linear between and clamped (either order).
double confidenceRamp(double x, double zeroAt, double oneAt);

/// The confidence of every slice; `ed` is the end-diastolic frame (the slices are compared
/// there). Slices with no kept frame get 0. The centre-line and neighbour terms need three
/// slices with contours at end-diastole (1 otherwise: nothing to compare with).
std::vector<SliceConfidence> shortAxisConfidence(const std::vector<SliceContoursOverCycle>& slices, int ed);

} // namespace tagmesh
