#include "tagmesh/segmentation/WallConfinement.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tagmesh {

namespace {

// 1 on the pixels whose centres the contour encloses, by the even-odd rule that
// insideMyocardium applies (TagCrossings.cxx), a row at a time: along row v, pixel u is inside
// when an odd number of the edges' crossings of the row lie beyond it.
std::vector<char> inside(const Contour2D& c, int w, int h)
{
  std::vector<char> m(static_cast<std::size_t>(w) * h, 0);
  const std::size_t n = c.points.size();
  std::vector<double> xs;
  for (int v = 0; v < h; ++v) {
    xs.clear();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const auto& a = c.points[i];
      const auto& b = c.points[j];
      if ((a.y() > v) != (b.y() > v))
        xs.push_back((b.x() - a.x()) * (v - a.y()) / (b.y() - a.y()) + a.x());
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) // u in [xs[k], xs[k + 1])
      for (int u = std::max(0, static_cast<int>(std::ceil(xs[k]))); u < w && u < xs[k + 1]; ++u)
        m[static_cast<std::size_t>(v) * w + u] = 1;
  }
  return m;
}

} // namespace

FloatImage confinedToWall(const FloatImage& modulation, const Contour2D& endo, const Contour2D& epi)
{
  if (epi.empty())
    return modulation;
  const int w = modulation.columns, h = modulation.rows;
  std::vector<char> wall = inside(epi, w, h);
  if (!endo.empty()) {
    const std::vector<char> cavity = inside(endo, w, h);
    for (std::size_t k = 0; k < wall.size(); ++k)
      wall[k] = wall[k] && !cavity[k];
  }
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t k = 0; k < wall.size(); ++k)
    if (wall[k]) {
      sum += modulation.data[k];
      ++count;
    }
  if (count == 0)
    return modulation;
  FloatImage out = modulation;
  const float mean = static_cast<float>(sum / count);
  for (std::size_t k = 0; k < wall.size(); ++k)
    if (!wall[k])
      out.data[k] = mean;
  return out;
}

} // namespace tagmesh
