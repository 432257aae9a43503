#pragma once
// Where a contour drawn in pieces jumps. Experts and other tools leave gaps where the wall
// cannot be seen (the valve, the outflow tract, the RV insertions): a step wider than five
// median steps between consecutive points is a gap, not a segment of the wall.
#include <Eigen/Core>

#include <vector>

namespace tagmesh {

/// Five times the median step of P (open steps only); 0 for fewer than 2 points.
double gapThreshold(const Eigen::MatrixX3d& P);

/// The rows i after which P jumps to row i + 1 (wider than gapThreshold); with `closed`,
/// the closing step from the last row back to the first counts too (as i = rows - 1).
std::vector<Eigen::Index> contourGaps(const Eigen::MatrixX3d& P, bool closed);

} // namespace tagmesh
