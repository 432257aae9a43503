#include "tagmesh/segmentation/WallConfinement.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace tagmesh {

namespace {

constexpr int kShift = 4; // sub-pixel bits of the polygon's vertices

// 255 on the pixels cv::fillPoly fills for the contour: centres inside, and the outline's.
cv::Mat filled(const Contour2D& c, int w, int h)
{
  cv::Mat m = cv::Mat::zeros(h, w, CV_8U);
  std::vector<cv::Point> poly;
  for (const auto& p : c.points)
    poly.emplace_back(static_cast<int>(std::lround(p.x() * (1 << kShift))),
                      static_cast<int>(std::lround(p.y() * (1 << kShift))));
  cv::fillPoly(m, std::vector<std::vector<cv::Point>>{poly}, 255, cv::LINE_8, kShift);
  return m;
}

} // namespace

FloatImage confinedToWall(const FloatImage& modulation, const Contour2D& endo, const Contour2D& epi)
{
  if (epi.empty())
    return modulation;
  const int w = modulation.columns, h = modulation.rows;
  cv::Mat wall = filled(epi, w, h);
  if (!endo.empty())
    wall.setTo(0, filled(endo, w, h));
  double sum = 0;
  std::size_t n = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (wall.at<unsigned char>(y, x)) {
        sum += modulation.at(x, y);
        ++n;
      }
  if (n == 0)
    return modulation;
  FloatImage out = modulation;
  const float mean = static_cast<float>(sum / n);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (!wall.at<unsigned char>(y, x))
        out.at(x, y) = mean;
  return out;
}

} // namespace tagmesh
