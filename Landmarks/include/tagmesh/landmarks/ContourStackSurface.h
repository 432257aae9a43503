#pragma once
// A closed myocardial surface from the endo/epi contours of a dense short-axis stack (the way
// the original method built its generic model from a healthy volunteer's dense tMRI): per
// slice, in-plane signed distances to the endo- and epicardium; between slices, those
// distances interpolated linearly (shape-based interpolation); beyond the most apical
// contours, closed towards the apex; a flat base; then the zero level of
// max(d_epi, -d_endo, above-base) by marching cubes. Long-axis contours, when present, give
// the base level (their ends) and the endo/epi apex levels (their tips); without them the
// base is the most basal slice and the caps close one slice gap beyond the last contours.
#include "tagmesh/landmarks/SliceContours.h"

#include <Eigen/Core>

#include <vector>

namespace tagmesh {

struct ContourStackOptions {
  double voxel = 0.5; ///< mm, grid spacing of the signed distance volume
};

/// (V, F): the closed surface in patient mm, counter-clockwise seen from outside. Throws
/// Error for fewer than 3 short-axis slices with an epicardium, or non-parallel SA slices.
void contourStackSurface(const std::vector<SliceContours>& slices, const ContourStackOptions& options,
                         Eigen::MatrixX3d& V, Eigen::MatrixX3i& F);

} // namespace tagmesh
