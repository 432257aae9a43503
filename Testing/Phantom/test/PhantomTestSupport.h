#pragma once
// Helpers the phantom's tests share: a small fast study's options, a written study's files
// as bytes (to compare two runs byte for byte), a point's distance to a polygon, and an
// image sampled between pixels.
#include "tagmesh/phantom/PhantomOptions.h"
#include "tagmesh/segmentation/SliceImage.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace tagmesh::phantom::fixtures {

/// 2 SA + 1 LA slices, 3 frames, 64 x 64 pixels of 2.5 mm.
inline PhantomOptions smallOptions(std::uint64_t seed)
{
  PhantomOptions o;
  o.seed = seed;
  o.saSlices = 2;
  o.laSlices = 1;
  o.frames = 3;
  o.matrix = 64;
  o.pixelSize = 2.5;
  return o;
}

inline std::string readAll(const std::filesystem::path& p)
{
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Every file under `dir` by its relative path.
inline std::map<std::string, std::string> treeContents(const std::filesystem::path& dir)
{
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      out[std::filesystem::relative(e.path(), dir).string()] = readAll(e.path());
  return out;
}

/// Distance (pixels) from p to the closed polygon P (rows: vertices).
inline double distanceToPolygon(const Eigen::MatrixX2d& P, const Eigen::Vector2d& p)
{
  double best = 1e300;
  for (Eigen::Index i = 0, j = P.rows() - 1; i < P.rows(); j = i++) {
    const Eigen::Vector2d a = P.row(j).transpose(), b = P.row(i).transpose();
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - p).norm());
  }
  return best;
}

/// Bilinear sample of `frame` at pixel (u, v); (u + 1, v + 1) must lie inside the image.
inline double bilinear(const SliceImage& img, int frame, double u, double v)
{
  const int u0 = static_cast<int>(std::floor(u)), v0 = static_cast<int>(std::floor(v));
  const double a = u - u0, b = v - v0;
  auto at = [&](int x, int y) { return static_cast<double>(img.at(frame, x, y)); };
  return (1 - a) * (1 - b) * at(u0, v0) + a * (1 - b) * at(u0 + 1, v0) + (1 - a) * b * at(u0, v0 + 1) +
         a * b * at(u0 + 1, v0 + 1);
}

} // namespace tagmesh::phantom::fixtures
