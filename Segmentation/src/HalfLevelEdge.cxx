#include "tagmesh/segmentation/HalfLevelEdge.h"

#include "tagmesh/segmentation/Median.h"

#include <algorithm>
#include <cmath>

namespace tagmesh {

double halfLevelCrossing(const std::vector<double>& profile, int at, int window, double inner, double outer,
                         int last)
{
  last = std::min<int>(last, static_cast<int>(profile.size()) - 1);
  if (at < 0 || at > last || window < 1 || inner == outer)
    return at;
  const double half = 0.5 * (inner + outer);
  const double sign = outer > inner ? 1.0 : -1.0; // the profile rises through the edge
  double best = at, bestDistance = window + 1.0;
  for (int n = std::max(0, at - window); n < std::min(last, at + window); ++n) {
    const double a = sign * (profile[n] - half), b = sign * (profile[n + 1] - half);
    if (a > 0 || b <= 0)
      continue; // not passing from the inner side to the outer side here
    const double x = n + (a == b ? 0.0 : -a / (b - a));
    if (std::abs(x - at) < bestDistance) {
      bestDistance = std::abs(x - at);
      best = x;
    }
  }
  return bestDistance <= window ? best : at;
}

std::vector<double> wallMiddle(const std::vector<double>& profile, int start, int thickness)
{
  std::vector<double> out;
  for (int t = thickness / 4; t < 3 * thickness / 4 && start + t < static_cast<int>(profile.size()); ++t)
    out.push_back(profile[start + t]);
  return out;
}

std::vector<double> halfLevelEndocardium(const std::vector<std::vector<double>>& profiles, const std::vector<int>& endo,
                                         const std::vector<double>& wallLevels, const std::vector<int>& window,
                                         const std::vector<int>& last, double dr, double blood, double minGap)
{
  const int near = static_cast<int>(1.5 / dr), far = static_cast<int>(3.0 / dr);
  std::vector<double> out(endo.begin(), endo.end());
  for (std::size_t k = 0; k < profiles.size(); ++k) {
    std::vector<double> pool;
    for (int n = std::max(0, endo[k] - far); n <= endo[k] - near; ++n)
      pool.push_back(profiles[k][n]);
    const double inner = pool.empty() ? blood : median(pool);
    if (inner - wallLevels[k] >= minGap)
      out[k] = halfLevelCrossing(profiles[k], endo[k], window[k], inner, wallLevels[k], last[k]);
  }
  return out;
}

} // namespace tagmesh
