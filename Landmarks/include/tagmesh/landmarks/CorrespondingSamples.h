#pragma once
// The sampling rule that makes landmark k of the image and landmark k of the model (and of
// neighbouring slices) correspond: closed contours start where the half-plane from the
// centre along the frame's reference direction crosses them and run counter-clockwise seen
// from the base; open (long-axis) curves start at the base end on the reference side of the
// axis. Samples are evenly spaced by arc length.
#include "tagmesh/landmarks/ContourSampling.h"
#include "tagmesh/landmarks/LVFrame.h"

#include <optional>
#include <vector>

namespace tagmesh {

/// `count` positions on the closed polyline P around `centre`. Throws Error when the
/// reference half-plane does not cross P (the centre lies outside it).
std::vector<ArcPosition> closedContourSamples(const Eigen::MatrixX3d& P, const LVFrame& frame,
                                              const Eigen::Vector3d& centre, int count);

/// `count` positions (both ends included) on the open polyline P lying in the plane of
/// `planeNormal`.
std::vector<ArcPosition> openContourSamples(const Eigen::MatrixX3d& P, const LVFrame& frame,
                                            const Eigen::Vector3d& planeNormal, int count);

/// The unit direction in the plane of `planeNormal` across the axis, on the reference side
/// (angle in (-90, 90] degrees from the reference).
Eigen::Vector3d acrossAxis(const LVFrame& frame, const Eigen::Vector3d& planeNormal);

/// Whether the open polyline P starts at its end on the reference side (the order in which
/// openContourSamples samples it).
bool startsOnReferenceSide(const Eigen::MatrixX3d& P, const LVFrame& frame, const Eigen::Vector3d& planeNormal);

/// The vertex of the open polyline P farthest towards the apex, when it lies between the
/// ends by at least a fifth of the curve's length (the curve turns round the apex).
std::optional<ArcPosition> apexOfOpenContour(const Eigen::MatrixX3d& P, const LVFrame& frame);

} // namespace tagmesh
