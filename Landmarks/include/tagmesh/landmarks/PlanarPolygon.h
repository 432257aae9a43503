#pragma once
// 2D polygon predicates on slice-plane coordinates (N x 2, implicitly closed).
#include <Eigen/Core>

namespace tagmesh {

/// Even-odd rule; points exactly on an edge may fall on either side.
bool pointInPolygon(const Eigen::MatrixX2d& polygon, const Eigen::Vector2d& p);
/// Signed area (positive counter-clockwise).
double polygonArea(const Eigen::MatrixX2d& polygon);

} // namespace tagmesh
