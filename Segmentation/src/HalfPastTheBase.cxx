#include "tagmesh/segmentation/HalfPastTheBase.h"

#include <algorithm>
#include <set>

namespace tagmesh {

std::vector<int> halfPastTheBase(const std::vector<double>& level, const std::vector<bool>& leftOut,
                                 const std::vector<bool>& open, double deepest)
{
  const int n = static_cast<int>(level.size());
  std::set<int> added;
  if (std::all_of(leftOut.begin(), leftOut.end(), [](bool b) { return b; }))
    return {};
  auto at = [n](int f) { return ((f % n) + n) % n; };
  for (int start = 0; start < n; ++start) {
    if (!leftOut[start] || leftOut[at(start - 1)])
      continue; // not the first frame of a run
    int end = start; // the run's last frame
    double darkest = level[start];
    while (leftOut[at(end + 1)]) {
      end = at(end + 1);
      darkest = std::min(darkest, level[end]);
    }
    if (!(darkest < deepest))
      continue;
    const double half = 0.5 * (1 + darkest);
    for (int step : {-1, 1})
      for (int f = at(step < 0 ? start - 1 : end + 1); !leftOut[f] && !added.count(f) && open[f] && level[f] < half;
           f = at(f + step))
        added.insert(f);
  }
  return {added.begin(), added.end()};
}

} // namespace tagmesh
