#pragma once
// Even arc-length sampling of contours (the landmark sampler of the method).
// P is an N x D polyline (D = 2 or 3), in order along the contour.
#include <Eigen/Core>

#include <vector>

namespace tagmesh {

/// Length of the polyline; `closed` adds the segment from the last point back to the first.
double polylineLength(const Eigen::MatrixXd& P, bool closed);

/// `count` points evenly spaced by arc length. Closed: the first sample is P.row(0) and the
/// spacing is length/count. Open: both end points are kept, spacing length/(count-1).
/// Throws Error for fewer than 2 points, count < 1 (open: < 2), or zero length.
Eigen::MatrixXd resampleByArcLength(const Eigen::MatrixXd& P, int count, bool closed);

/// A place on a polyline: segment s runs from P.row(s) to P.row((s + 1) % N), t in [0, 1].
struct ArcPosition {
  int segment = 0;
  double t = 0;
};

/// Arc length from P.row(0) to the start of each segment, plus the total at the end.
std::vector<double> cumulativeArcLength(const Eigen::MatrixXd& P, bool closed);
/// The position at arc length `a` (closed: taken modulo the length; open: clamped).
ArcPosition arcPosition(const std::vector<double>& cumulative, double a, bool closed);
/// The point at `position`.
Eigen::VectorXd pointAt(const Eigen::MatrixXd& P, const ArcPosition& position);

/// Number of samples for about `spacing` mm between them (at least 3 closed, 2 open).
int sampleCountForSpacing(const Eigen::MatrixXd& P, double spacing, bool closed);

} // namespace tagmesh
