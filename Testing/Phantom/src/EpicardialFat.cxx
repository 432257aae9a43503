#include "tagmesh/phantom/EpicardialFat.h"

#include "tagmesh/phantom/Random.h"
#include "tagmesh/phantom/Degrees.h"

#include <algorithm>
#include <cmath>

namespace tagmesh::phantom {
namespace {

double gaussian(double x, double width) { return std::exp(-(x / width) * (x / width)); }

} // namespace

EpicardialFat makeEpicardialFat(double maxMm, double rvHalfWidth, std::uint64_t seed)
{
  Random rng(hashSeed(seed, 0xfa7, 1));
  EpicardialFat f;
  f.maxMm = maxMm;
  f.avZ = rng.uniform(-4.0, -1.0);
  f.avWidth = rng.uniform(6.0, 9.0);
  f.grooveAnterior = M_PI + rvHalfWidth + rng.uniform(-5, 5) * kDeg;
  f.grooveInferior = M_PI - rvHalfWidth + rng.uniform(-5, 5) * kDeg;
  f.grooveWidth = rng.uniform(10, 15) * kDeg;
  f.thin = rng.uniform(0.08, 0.16);
  f.thinAmplitude = rng.uniform(0.2, 0.6);
  f.thinPhase = rng.uniform(-M_PI, M_PI);
  return f;
}

double fatThickness(const EpicardialFat& f, const LVShape& shape, double phi, double z)
{
  if (z > shape.baseZ + f.zTop)
    return 0.0;
  const double av = gaussian(z - f.avZ, f.avWidth);
  // Grooves run from the base to the apex, fading over the apical quarter of the heart.
  const double toApex = std::clamp((z - shape.apexZ()) / (0.25 * (shape.baseZ - shape.apexZ())), 0.0, 1.0);
  const double iv = toApex * std::min(1.0, gaussian(std::remainder(phi - f.grooveAnterior, 2 * M_PI), f.grooveWidth) +
                                               gaussian(std::remainder(phi - f.grooveInferior, 2 * M_PI), f.grooveWidth));
  const double thin = f.thin * (1 + f.thinAmplitude * std::cos(phi - f.thinPhase));
  return f.maxMm * (1 - (1 - av) * (1 - iv) * (1 - thin));
}

double distanceOutside(const Spheroid& s, double r, double z)
{
  const double t = (z - s.zc) / s.a;
  const double L = std::sqrt(r * r / (s.b * s.b) + t * t);
  if (L == 0)
    return -s.b;
  const double gr = r / (s.b * s.b * L), gz = (z - s.zc) / (s.a * s.a * L);
  return (L - 1) / std::hypot(gr, gz);
}

bool inEpicardialFat(const EpicardialFat& f, const LVShape& shape, double r, double phi, double z)
{
  const double d = distanceOutside(shape.epi, r, z);
  return d >= 0 && d < fatThickness(f, shape, phi, z);
}

} // namespace tagmesh::phantom
