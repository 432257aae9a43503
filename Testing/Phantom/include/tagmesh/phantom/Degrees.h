#pragma once
// Angles of the phantom's options are in degrees; its geometry works in radians.
#include <cmath>

namespace tagmesh::phantom {

inline constexpr double kDeg = M_PI / 180.0; ///< radians per degree

} // namespace tagmesh::phantom
