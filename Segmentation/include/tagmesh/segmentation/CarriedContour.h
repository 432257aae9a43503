#pragma once
// A contour carried from one frame to another by the motion of the wall's material markers:
// the affine map that takes the markers' positions in one frame to theirs in the other. At
// end-diastole the blood is tagged like the wall and the pool has little contrast; a frame
// later the tags have washed out of the blood and the endocardium is clear, and the wall has
// moved by about what an affine map of its markers says.
#include "tagmesh/segmentation/Contour2D.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace tagmesh {

/// The least-squares affine map (x' = A x + t, as [A t]) taking each of `from` to the same
/// index of `to`; none with fewer than `minPairs` pairs, or when the map is near-singular.
std::optional<Eigen::Matrix<double, 2, 3>> pairedAffineMap(const std::vector<Eigen::Vector2d>& from,
                                                           const std::vector<Eigen::Vector2d>& to,
                                                           std::size_t minPairs = 6);

/// `c` taken back through the inverse of `map` (a contour of the frame `map` maps to).
Contour2D mappedBack(const Contour2D& c, const Eigen::Matrix<double, 2, 3>& map);

} // namespace tagmesh
