#pragma once
// The least concave function above a series: the trend a wall's level follows as its tags
// fade (it only brightens, ever more slowly), bridging the frames that dip below it.
#include <vector>

namespace tagmesh {

/// The least concave function lying on or above the points (x[k], y[k]), evaluated at each
/// x[k]; x strictly increasing. Empty when x is.
std::vector<double> concaveEnvelope(const std::vector<double>& x, const std::vector<double>& y);

} // namespace tagmesh
