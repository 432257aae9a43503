#include "tagmesh/landmarks/PlanarPolygon.h"

namespace tagmesh {

bool pointInPolygon(const Eigen::MatrixX2d& poly, const Eigen::Vector2d& p)
{
  bool inside = false;
  const Eigen::Index n = poly.rows();
  for (Eigen::Index i = 0, j = n - 1; i < n; j = i++) {
    const double yi = poly(i, 1), yj = poly(j, 1);
    if ((yi > p.y()) != (yj > p.y())) {
      const double x = poly(i, 0) + (p.y() - yi) * (poly(j, 0) - poly(i, 0)) / (yj - yi);
      if (p.x() < x)
        inside = !inside;
    }
  }
  return inside;
}

double polygonArea(const Eigen::MatrixX2d& poly)
{
  double a = 0;
  const Eigen::Index n = poly.rows();
  for (Eigen::Index i = 0, j = n - 1; i < n; j = i++)
    a += poly(j, 0) * poly(i, 1) - poly(i, 0) * poly(j, 1);
  return 0.5 * a;
}

} // namespace tagmesh
