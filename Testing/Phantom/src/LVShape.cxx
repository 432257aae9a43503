#include "tagmesh/phantom/LVShape.h"

#include <algorithm>
#include <cmath>

namespace tagmesh::phantom {

double Spheroid::radiusAt(double z) const
{
  const double t = (z - zc) / a;
  return t * t >= 1 ? 0.0 : b * std::sqrt(1 - t * t);
}

double Spheroid::level(double r, double z) const
{
  const double t = (z - zc) / a;
  return std::sqrt(r * r / (b * b) + t * t) - 1.0;
}

double Spheroid::capVolume(double zTop) const
{
  const double h = std::clamp(zTop - zc, -a, a);
  // pi b^2 * integral_{-a}^{h} (1 - s^2/a^2) ds
  return M_PI * b * b * ((h + a) - (h * h * h + a * a * a) / (3 * a * a));
}

LVShape::Region LVShape::classify(double r, double z) const
{
  if (z > baseZ)
    return Region::AboveBase;
  if (endo.level(r, z) < 0)
    return Region::Cavity;
  if (epi.level(r, z) < 0)
    return Region::Myocardium;
  return Region::Outside;
}

} // namespace tagmesh::phantom
