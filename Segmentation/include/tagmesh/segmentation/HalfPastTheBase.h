#pragma once
// When a basal slice's slab is more than half past the base: the half level in time. As the
// base descends through the slab in systole the wall's level falls from the myocardium's to
// that of what lies above the base (AV-groove fat, the mitral inflow), and the slab is half
// past the base where it is half way between the two, as an edge is half way between its two
// sides. The frames already left out above the base give the second level: their darkest.
#include <vector>

namespace tagmesh {

/// Frames next to a run of frames left out above the base (`leftOut`, the cycle wrapping
/// round) where `level`, the wall's level as a fraction of the myocardium's (1: the slab all
/// myocardium), is under half way between 1 and the run's darkest: more of the slab is past
/// the base than in the LV there. A run grows frame by frame while its next frame qualifies
/// and is `open` (found, not drawn by the user). A run whose darkest is not under `deepest`
/// has not taken the whole slab past the base, so its darkest is not the level above the
/// base: it is left as it is. The frames returned, in increasing order.
std::vector<int> halfPastTheBase(const std::vector<double>& level, const std::vector<bool>& leftOut,
                                 const std::vector<bool>& open, double deepest);

} // namespace tagmesh
