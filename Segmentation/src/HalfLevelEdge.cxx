#include "tagmesh/segmentation/HalfLevelEdge.h"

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

} // namespace tagmesh
