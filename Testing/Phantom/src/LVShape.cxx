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

LVShape LVShape::small()
{
  // Searched over subject scale 0.97-1.07, axial stretch 0.95-1.05 and both base descents
  // (docs/phantom.md): the apical SA slice's cavity stays 11-20 mm across at ED, its ES area
  // 16-20 % of ED, its ES wall 18-21 mm.
  LVShape s;
  s.endo = {64.0, 16.0, -12.0}; // apex 76 mm below the base
  s.epi = {64.0, 29.0, -24.0};  // apex 88 mm below the base: 12 mm apical wall
  return s;
}

} // namespace tagmesh::phantom
