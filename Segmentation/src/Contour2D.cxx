#include "tagmesh/segmentation/Contour2D.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tagmesh {

Eigen::Vector2d contourCentroid(const Contour2D& c)
{
  Eigen::Vector2d s = Eigen::Vector2d::Zero();
  for (const auto& p : c.points)
    s += p;
  return c.points.empty() ? s : Eigen::Vector2d(s / static_cast<double>(c.points.size()));
}

double rayContourDistance(const Contour2D& c, const Eigen::Vector2d& o, const Eigen::Vector2d& d)
{
  double best = -1;
  const std::size_t n = c.points.size();
  const std::size_t edges = c.closed ? n : (n ? n - 1 : 0);
  for (std::size_t i = 0; i < edges; ++i) {
    const Eigen::Vector2d a = c.points[i], b = c.points[(i + 1) % n];
    const Eigen::Vector2d e = b - a;
    const double den = d.x() * e.y() - d.y() * e.x();
    if (std::abs(den) < 1e-12)
      continue;
    const Eigen::Vector2d w = a - o;
    const double t = (w.x() * e.y() - w.y() * e.x()) / den; // along the ray
    const double s = (w.x() * d.y() - w.y() * d.x()) / den; // along the edge
    if (t >= 0 && s >= 0 && s <= 1 && (best < 0 || t < best))
      best = t;
  }
  return best;
}

double contourDistance(const Contour2D& c, const Eigen::Vector2d& p)
{
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = c.points.size();
  const std::size_t edges = c.closed ? n : (n ? n - 1 : 0);
  for (std::size_t i = 0; i < edges && n >= 2; ++i) {
    const Eigen::Vector2d a = c.points[i], e = c.points[(i + 1) % n] - a;
    const double t = std::clamp(e.squaredNorm() > 0 ? (p - a).dot(e) / e.squaredNorm() : 0.0, 0.0, 1.0);
    best = std::min(best, (a + t * e - p).norm());
  }
  return best;
}

double contourArea(const Contour2D& c)
{
  double a = 0;
  const std::size_t n = c.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = c.points[i];
    const auto& q = c.points[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return std::abs(0.5 * a);
}

} // namespace tagmesh
