#pragma once
// A contour in pixel coordinates (u = column, v = row) and the plane geometry it needs.
#include <Eigen/Core>

#include <vector>

namespace tagmesh {

struct Contour2D {
  std::vector<Eigen::Vector2d> points; ///< in order along the contour
  bool closed = true;
  bool empty() const { return points.size() < 3; }
};

/// Mean of the points (the centre of a star-shaped contour's rays).
Eigen::Vector2d contourCentroid(const Contour2D& c);
/// Distance from `centre` along the unit direction `dir` to the first crossing with the
/// contour's edges, or a negative value when the ray misses it.
double rayContourDistance(const Contour2D& c, const Eigen::Vector2d& centre, const Eigen::Vector2d& dir);
/// Distance from p to the nearest point of the contour's edges (the last point to the first
/// too when closed); infinity for a contour of no edge.
double contourDistance(const Contour2D& c, const Eigen::Vector2d& p);
/// Area enclosed by a closed contour (pixels^2, positive).
double contourArea(const Contour2D& c);

} // namespace tagmesh
