#pragma once
// Breath-hold misregistration of a short-axis stack without long-axis contours: nothing
// crosses the SA planes, but the LV's centre line runs nearly straight through the stack
// while each slice's breath-hold moves its heart 2-5 mm in its plane. Each slice's cavity
// centroid is taken onto a straight line fitted through all of them (least squares,
// Huber-weighted, a few rounds): a common translation of the heart stays, as with the
// crossing-based shifts of SliceAlignment.h.
#include "tagmesh/landmarks/SliceAlignment.h"

namespace tagmesh {

/// Shifts of the SA slices of `slices` onto their centres' line (LA slices: zero). All zero,
/// with `skipped` saying why, for fewer than `minSlices` SA slices. rmsBefore: the centres'
/// distance to the line; rmsAfter: the same after the shifts (0 up to rounding).
SliceAlignment shiftsToCentreLine(const std::vector<SliceContours>& slices, int minSlices = 4, double huberMm = 1.0);

} // namespace tagmesh
