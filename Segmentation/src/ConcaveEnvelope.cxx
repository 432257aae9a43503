#include "tagmesh/segmentation/ConcaveEnvelope.h"

#include <cstddef>

namespace tagmesh {

std::vector<double> concaveEnvelope(const std::vector<double>& x, const std::vector<double>& y)
{
  // The upper hull by the monotone chain: a point under the chord of its neighbours goes.
  std::vector<std::size_t> hull;
  for (std::size_t k = 0; k < x.size(); ++k) {
    while (hull.size() >= 2) {
      const std::size_t a = hull[hull.size() - 2], b = hull.back();
      if ((y[b] - y[a]) * (x[k] - x[a]) > (y[k] - y[a]) * (x[b] - x[a]))
        break;
      hull.pop_back();
    }
    hull.push_back(k);
  }
  std::vector<double> out(x.size());
  std::size_t h = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    while (h + 1 < hull.size() && x[hull[h + 1]] < x[k])
      ++h;
    const std::size_t a = hull[h], b = hull[h + 1 < hull.size() ? h + 1 : h];
    out[k] = a == b ? y[a] : y[a] + (y[b] - y[a]) * (x[k] - x[a]) / (x[b] - x[a]);
  }
  return out;
}

} // namespace tagmesh
