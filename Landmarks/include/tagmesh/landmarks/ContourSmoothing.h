#pragma once
// Drawing noise out of a contour before landmarks are sampled from it: each point replaced
// by a local quadratic fit of its neighbours along the contour (Gaussian weights over arc
// length, per coordinate). A quadratic follows the wall's curvature, so a smooth contour
// stays where it is (a local mean would shrink a 25 mm circle by 0.3 mm at 4 mm); noise of
// 1 mm per point falls to about 0.5 mm. Pieces of a contour (steps wider than 5 median
// steps) are smoothed each on its own; a closed contour wraps around, with its width kept
// within a quarter of its radius (a quadratic cannot follow a whole small loop).
#include <Eigen/Core>

namespace tagmesh {

/// `P` (points in order) smoothed with Gaussian width `sigmaMm` along the contour; `P` itself
/// when sigmaMm is 0; a piece of fewer than 5 points, or whose width would be below its
/// point spacing, as it is.
Eigen::MatrixX3d smoothContour(const Eigen::MatrixX3d& P, bool closed, double sigmaMm);

} // namespace tagmesh
