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

/// The samples of the middle half of a wall `thickness` samples thick from sample `start` of
/// `profile` (away from both edges' blur): what its level is read from.
std::vector<double> wallMiddle(const std::vector<double>& profile, int start, int thickness);

/// The endocardium on rays of samples `dr` px apart: per ray k, the crossing of profiles[k]
/// nearest endo[k] (within window[k] samples, up to sample last[k]) of the level half way
/// between the blood plateau 1.5-3 px inside endo[k] (`blood` where the ray has none) and
/// wallLevels[k]; endo[k] itself where those levels differ by less than `minGap`. In samples.
std::vector<double> halfLevelEndocardium(const std::vector<std::vector<double>>& profiles, const std::vector<int>& endo,
                                         const std::vector<double>& wallLevels, const std::vector<int>& window,
                                         const std::vector<int>& last, double dr, double blood, double minGap);

} // namespace tagmesh
