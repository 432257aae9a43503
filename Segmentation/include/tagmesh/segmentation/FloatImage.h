#pragma once
// A single-channel float image, row-major, as the tag analysis and boundary steps use it
// (no OpenCV or ITK types in public headers). Pixel (u, v) = column u, row v; pixel centres
// at integer coordinates, as in SliceGeometry.
#include "tagmesh/segmentation/SliceImage.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tagmesh {

struct FloatImage {
  int columns = 0;
  int rows = 0;
  std::vector<float> data;

  FloatImage() = default;
  FloatImage(int c, int r, float value = 0.f) : columns(c), rows(r), data(static_cast<std::size_t>(c) * r, value) {}
  bool empty() const { return data.empty(); }
  float& at(int u, int v) { return data[static_cast<std::size_t>(v) * columns + u]; }
  float at(int u, int v) const { return data[static_cast<std::size_t>(v) * columns + u]; }
  bool inside(double u, double v) const { return u >= 0 && v >= 0 && u <= columns - 1 && v <= rows - 1; }
  /// Bilinear value at (u, v); coordinates are clamped to the image.
  double sample(double u, double v) const
  {
    u = std::clamp(u, 0.0, columns - 1.0);
    v = std::clamp(v, 0.0, rows - 1.0);
    const int u0 = std::min(static_cast<int>(u), columns - 2 < 0 ? 0 : columns - 2);
    const int v0 = std::min(static_cast<int>(v), rows - 2 < 0 ? 0 : rows - 2);
    const int u1 = std::min(u0 + 1, columns - 1), v1 = std::min(v0 + 1, rows - 1);
    const double a = u - u0, b = v - v0;
    return (1 - a) * (1 - b) * at(u0, v0) + a * (1 - b) * at(u1, v0) + (1 - a) * b * at(u0, v1) + a * b * at(u1, v1);
  }
};

/// Frame `frame` of `image` as floats (raw stored values).
inline FloatImage frameImage(const SliceImage& image, int frame)
{
  FloatImage out(image.geometry.columns, image.geometry.rows);
  const auto& f = image.frames.at(frame);
  std::transform(f.begin(), f.end(), out.data.begin(), [](std::uint16_t x) { return static_cast<float>(x); });
  return out;
}

} // namespace tagmesh
