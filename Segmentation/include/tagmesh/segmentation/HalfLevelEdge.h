#pragma once
// Where a sampled profile crosses half way between the levels on either side of an edge.
// An image slice is a slab: where the boundary moves through it (the apex, an oblique wall)
// the edge is a ramp, and its steepest point lies where most of the slab's boundary is,
// not at the slab's centre plane. Half way between the two plateaus half of the slab lies
// on either side, which for a boundary moving monotonically through a symmetric slice
// profile is the boundary at the centre plane (and for a sharp edge the same point).
#include <vector>

namespace tagmesh {

/// Position, in samples, nearest to `at` within `window` samples either side at which
/// `profile` (samples 0..last) passes the level half way between `inner` (before the edge)
/// and `outer` (after it), linearly interpolated; `at` when it does not pass it there.
double halfLevelCrossing(const std::vector<double>& profile, int at, int window, double inner, double outer,
                         int last);

} // namespace tagmesh
