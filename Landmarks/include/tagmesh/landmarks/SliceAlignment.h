#pragma once
// Breath-hold misregistration between slices, estimated from where the slices' contours
// cross: each slice is acquired in a breath-hold of its own, so the heart sits 2-5 mm apart
// from slice to slice in their planes. A long-axis contour crosses every short-axis plane it
// passes through, and there it should meet that slice's contour of the same wall. Each
// slice's in-plane shift is found by least squares over those crossings (point to contour
// line, Gauss-Newton, a few rounds), jointly for SA and LA slices. A common translation of
// the heart is not seen by the crossings (only at second order): the shifts are given
// relative to the heart's mean position, adding up to zero, and a small ridge term keeps the
// solves well posed.
#include "tagmesh/landmarks/SliceContours.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tagmesh {

struct SliceAlignmentOptions {
  int rounds = 10;
  double maxCrossingMm = 10; ///< a crossing farther than this from the contour says nothing
  double huberMm = 1;        ///< crossings farther than this weigh less (Huber)
  double ridge = 0.01;       ///< weight of the shifts' size against the crossings' misfit
  double minCrossingSine = 0.25; ///< LA curves crossing an SA plane at a shallower angle are not used
  int minLongAxisViews = 2;  ///< fewer LA views crossing the SA slices: no correction (all shifts zero)
};

struct SliceShift {
  std::string slice;
  Eigen::Vector3d shift = Eigen::Vector3d::Zero(); ///< mm, in the slice's plane; add it to its contours
  int crossings = 0;                               ///< crossings that informed it
};

struct SliceAlignment {
  std::vector<SliceShift> shifts;   ///< one per slice, in the slices' order
  int crossings = 0;                ///< SA-LA crossings used
  double rmsBefore = 0, rmsAfter = 0; ///< mm, distance of the crossings to their contours
  std::string skipped;              ///< why no shift was estimated ("" when they were)
  std::string method = "crossings"; ///< or "centre line" (CentreLineAlignment.h)
};

/// The shifts of `slices`; all zero, with `skipped` saying why, when fewer than
/// minLongAxisViews LA views cross the SA slices.
SliceAlignment estimateSliceShifts(const std::vector<SliceContours>& slices, const SliceAlignmentOptions& options = {});

/// `slices` with every contour (and plane point) moved by its slice's shift.
std::vector<SliceContours> shiftSlices(const std::vector<SliceContours>& slices, const SliceAlignment& alignment);

} // namespace tagmesh
