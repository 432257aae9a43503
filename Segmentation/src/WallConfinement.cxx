#include "tagmesh/segmentation/WallConfinement.h"

#include "Fourier.h"

#include <opencv2/imgproc.hpp>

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

std::vector<char> wallMask(const Contour2D& endo, const Contour2D& epi, int w, int h)
{
  std::vector<char> wall = inside(epi, w, h);
  if (!endo.empty()) {
    const std::vector<char> cavity = inside(endo, w, h);
    for (std::size_t k = 0; k < wall.size(); ++k)
      wall[k] = wall[k] && !cavity[k];
  }
  return wall;
}

// `image` over `level`, floored at 5 % of `reference`'s maximum.
FloatImage dividedBy(const FloatImage& image, const FloatImage& level, const FloatImage& reference)
{
  float top = 0;
  for (float x : reference.data)
    top = std::max(top, x);
  const float floor = 0.05f * top;
  FloatImage out = image;
  for (std::size_t k = 0; k < out.data.size(); ++k)
    out.data[k] = image.data[k] / std::max(level.data[k], floor);
  return out;
}

// `modulation` with every pixel off `wall` at the mean over it (unchanged when it is empty).
FloatImage confinedTo(const FloatImage& modulation, const std::vector<char>& wall)
{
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

} // namespace

FloatImage tagModulation(const FloatImage& image, const FloatImage& detagged)
{
  return dividedBy(image, detagged, detagged);
}

FloatImage wallModulation(const FloatImage& image, const FloatImage& detagged, const Contour2D& endo,
                          const Contour2D& epi, double sigma)
{
  if (epi.empty())
    return tagModulation(image, detagged);
  FloatImage level = detagged;
  const int w = image.columns, h = image.rows;
  const std::vector<char> wall = wallMask(endo, epi, w, h);
  if (std::find(wall.begin(), wall.end(), 1) != wall.end()) {
    FloatImage masked(w, h), weight(w, h);
    for (std::size_t k = 0; k < wall.size(); ++k)
      if (wall[k]) {
        masked.data[k] = detagged.data[k];
        weight.data[k] = 1;
      }
    cv::Mat num = detail::toMat(masked), den = detail::toMat(weight);
    cv::GaussianBlur(num, num, cv::Size(), sigma, sigma, cv::BORDER_CONSTANT);
    cv::GaussianBlur(den, den, cv::Size(), sigma, sigma, cv::BORDER_CONSTANT);
    const FloatImage n = detail::toFloatImage(num), d = detail::toFloatImage(den);
    for (std::size_t k = 0; k < wall.size(); ++k)
      if (wall[k] && d.data[k] > 1e-6f)
        level.data[k] = n.data[k] / d.data[k];
  }
  return confinedTo(dividedBy(image, level, detagged), wall); // the wall found once for both
}

FloatImage confinedToWall(const FloatImage& modulation, const Contour2D& endo, const Contour2D& epi)
{
  if (epi.empty())
    return modulation;
  return confinedTo(modulation, wallMask(endo, epi, modulation.columns, modulation.rows));
}

} // namespace tagmesh
