#include "tagmesh/landmarks/StackPlacement.h"

#include "tagmesh/landmarks/PlaneCut.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tagmesh {
namespace {

// The model's equivalent radius sqrt(area / pi) of its epicardial (largest) or endocardial
// (second, at least 5 % of the first) loop, at depths 0, h, 2h, ... below its base.
struct RadiusProfile {
  double step = 0;
  std::vector<double> epi, endo;

  double at(const std::vector<double>& r, double depth) const
  {
    const double u = std::max(0.0, depth / step);
    const std::size_t k = static_cast<std::size_t>(u);
    if (k + 1 >= r.size())
      return 0;
    return r[k] + (u - static_cast<double>(k)) * (r[k + 1] - r[k]);
  }
};

RadiusProfile modelProfile(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const LVFrame& mo)
{
  constexpr int levels = 80;
  RadiusProfile p;
  p.step = mo.length / levels;
  for (int k = 0; k <= levels; ++k) {
    std::vector<double> areas;
    for (const CutPolyline& c : cutByPlane(V, F, mo.base - k * p.step * mo.axis, mo.axis))
      if (c.closed && c.points.rows() >= 3)
        areas.push_back(std::abs(enclosedArea(c.points, mo.axis)));
    std::sort(areas.rbegin(), areas.rend());
    p.epi.push_back(areas.empty() ? 0 : std::sqrt(areas[0] / M_PI));
    p.endo.push_back(areas.size() >= 2 && areas[1] > 0.05 * areas[0] ? std::sqrt(areas[1] / M_PI) : 0);
  }
  p.epi.push_back(0); // past the apex
  p.endo.push_back(0);
  return p;
}

struct Observed {
  double depth, radius;
};

double misfit(const std::vector<Observed>& obs, const RadiusProfile& p, const std::vector<double>& r, double s, double d)
{
  double sum = 0;
  for (const Observed& o : obs) {
    const double e = o.radius - s * p.at(r, (o.depth + d) / s);
    sum += e * e;
  }
  return sum;
}

} // namespace

std::optional<StackPlacement> placeShortAxisStack(const std::vector<SliceContours>& slices, const LVFrame& image,
                                                  const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                                  const LVFrame& model, double minDepth)
{
  std::vector<Observed> epi, endo;
  double top = -std::numeric_limits<double>::max();
  for (const SliceContours& s : slices)
    if (s.role == SliceRole::SA)
      top = std::max(top, (s.planePoint - image.base).dot(image.axis));
  for (const SliceContours& s : slices) {
    if (s.role != SliceRole::SA)
      continue;
    const double depth = top - (s.planePoint - image.base).dot(image.axis);
    if (s.epi.rows() >= 3)
      epi.push_back({depth, std::sqrt(std::abs(enclosedArea(s.epi, s.normal)) / M_PI)});
    if (s.endo.rows() >= 3)
      endo.push_back({depth, std::sqrt(std::abs(enclosedArea(s.endo, s.normal)) / M_PI)});
  }
  const bool useEpi = epi.size() >= 3;
  const std::vector<Observed>& obs = useEpi ? epi : endo;
  if (obs.size() < 3 || model.length <= 0)
    return std::nullopt;
  double span = 0, largest = 0;
  for (const Observed& o : obs) {
    span = std::max(span, o.depth);
    largest = std::max(largest, o.radius);
  }
  if (span < 1.0)
    return std::nullopt;
  const RadiusProfile p = modelProfile(V, F, model);
  const std::vector<double>& r = useEpi ? p.epi : p.endo;
  const double widest = *std::max_element(r.begin(), r.end());
  if (widest <= 0)
    return std::nullopt;

  // A coarse grid over log scale and depth, then a finer one round its best.
  const double s0 = largest / widest;
  double bestS = s0, bestD = minDepth * s0 * model.length, best = std::numeric_limits<double>::max();
  auto search = [&](double sLo, double sHi, double dLo, double dHi, int n) {
    for (int i = 0; i <= n; ++i) {
      const double s = sLo * std::pow(sHi / sLo, static_cast<double>(i) / n);
      const double lo = std::max(dLo, minDepth * s * model.length);
      for (int j = 0; j <= n; ++j) {
        const double d = lo + (std::max(lo, dHi) - lo) * j / n;
        const double m = misfit(obs, p, r, s, d);
        if (m < best) {
          best = m;
          bestS = s;
          bestD = d;
        }
      }
    }
  };
  search(0.6 * s0, 2.0 * s0, 0.0, 0.4 * 2.0 * s0 * model.length, 100);
  const double ds = 0.02 * bestS, dd = 0.01 * bestS * model.length;
  search(bestS - ds, bestS + ds, bestD - dd, bestD + dd, 20);

  StackPlacement out;
  out.baseDepth = bestD;
  out.length = bestS * model.length;
  out.radiusRms = std::sqrt(best / static_cast<double>(obs.size()));
  out.slices = static_cast<int>(obs.size());
  out.epicardium = useEpi;
  return out;
}

} // namespace tagmesh
