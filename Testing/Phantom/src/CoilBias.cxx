#include "tagmesh/phantom/CoilBias.h"

#include "tagmesh/phantom/Random.h"

#include <algorithm>
#include <cmath>

namespace tagmesh::phantom {
namespace {

double polynomial(const CoilField& f, const Eigen::Vector3d& x)
{
  const Eigen::Vector3d d = (x - f.centre) / f.scale;
  const double e = f.axis.dot(d);
  return f.alpha * f.gradient.dot(d) + (1 - f.alpha) * e * e;
}

template <class Visit> void forEachPixelCentre(const ImagingPlan& plan, Visit visit)
{
  for (const PlannedSlice& s : plan.slices)
    for (int v = 0; v < s.geometry.rows; ++v)
      for (int u = 0; u < s.geometry.columns; ++u)
        visit(s.geometry.toPatient(u, v));
}

} // namespace

CoilField makeCoilField(const ImagingPlan& plan, double fraction, std::uint64_t seed)
{
  CoilField f;
  f.fraction = fraction;
  Random rng(hashSeed(seed, 0xc011, 1));
  // Anterior (LPS -y) chest coil, tilted at random by up to about 35 degrees.
  const double tilt = 0.7 * rng.uniform();
  f.gradient = (Eigen::Vector3d(0, -1, 0) + tilt * rng.unitVector()).normalized();
  f.axis = rng.unitVector();
  f.alpha = rng.uniform(0.6, 0.85);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const PlannedSlice& s : plan.slices)
    sum += s.geometry.center();
  f.centre = sum / static_cast<double>(plan.slices.size());
  f.scale = 100.0;
  f.pMin = 1e300;
  f.pMax = -1e300;
  forEachPixelCentre(plan, [&](const Eigen::Vector3d& x) {
    const double p = polynomial(f, x);
    f.pMin = std::min(f.pMin, p);
    f.pMax = std::max(f.pMax, p);
  });
  return f;
}

double coilSensitivity(const CoilField& f, const Eigen::Vector3d& x)
{
  const double half = 0.5 * (f.pMax - f.pMin);
  const double g = half > 0 ? (polynomial(f, x) - 0.5 * (f.pMax + f.pMin)) / half : 0.0;
  return 1 + f.fraction * std::clamp(g, -1.0, 1.0);
}

void applyCoilField(const CoilField& f, const SliceGeometry& g, std::vector<double>& signal)
{
  for (int v = 0; v < g.rows; ++v)
    for (int u = 0; u < g.columns; ++u)
      signal[static_cast<std::size_t>(v) * g.columns + u] *= coilSensitivity(f, g.toPatient(u, v));
}

} // namespace tagmesh::phantom
