#include "tagmesh/segmentation/PolarPath.h"

#include "tagmesh/segmentation/Error.h"

#include <cmath>
#include <limits>

namespace tagmesh {
namespace {

std::vector<int> openPath(const std::vector<const std::vector<double>*>& cols, const std::vector<int>& maxJumps,
                          double stepCost)
{
  const std::size_t K = cols.size();
  const int N = static_cast<int>(cols.front()->size());
  std::vector<double> acc(*cols.front()), next(N);
  std::vector<std::vector<int>> from(K, std::vector<int>(N, 0));
  for (std::size_t k = 1; k < K; ++k) {
    const int maxJump = std::max(0, maxJumps[k % maxJumps.size()]);
    for (int n = 0; n < N; ++n) {
      double best = std::numeric_limits<double>::infinity();
      int arg = n;
      for (int m = std::max(0, n - maxJump); m <= std::min(N - 1, n + maxJump); ++m) {
        const double c = acc[m] + stepCost * std::abs(n - m);
        if (c < best) {
          best = c;
          arg = m;
        }
      }
      next[n] = best + (*cols[k])[n];
      from[k][n] = arg;
    }
    acc.swap(next);
  }
  std::vector<int> path(K);
  int n = 0;
  for (int m = 1; m < N; ++m)
    if (acc[m] < acc[n])
      n = m;
  for (std::size_t k = K; k-- > 0;) {
    path[k] = n;
    n = from[k][n];
  }
  return path;
}

} // namespace

std::vector<int> minimalPolarPath(const std::vector<std::vector<double>>& cost, int maxJump, double stepCost, bool closed)
{
  return minimalPolarPath(cost, std::vector<int>(std::max<std::size_t>(1, cost.size()), maxJump), stepCost, closed);
}

std::vector<int> minimalPolarPath(const std::vector<std::vector<double>>& cost, const std::vector<int>& maxJumps,
                                  double stepCost, bool closed)
{
  if (cost.empty() || cost.front().empty())
    throw Error("polar path: empty cost table");
  for (const auto& c : cost)
    if (c.size() != cost.front().size())
      throw Error("polar path: columns of different lengths");
  if (maxJumps.size() != cost.size())
    throw Error("polar path: one jump limit per column needed");
  const std::size_t K = cost.size();
  std::vector<const std::vector<double>*> cols;
  const std::size_t repeats = closed ? 3 : 1;
  for (std::size_t r = 0; r < repeats; ++r)
    for (const auto& c : cost)
      cols.push_back(&c);
  const std::vector<int> path = openPath(cols, maxJumps, stepCost);
  if (!closed)
    return path;
  return std::vector<int>(path.begin() + K, path.begin() + 2 * K);
}

} // namespace tagmesh
