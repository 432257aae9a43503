#include "tagmesh/deformation/ScreenMask.h"

#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/OutputStage.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace tagmesh {
namespace {

cv::Mat toMat64(const FloatImage& image)
{
  cv::Mat m(image.rows, image.columns, CV_64F);
  for (int v = 0; v < image.rows; ++v)
    for (int u = 0; u < image.columns; ++u)
      m.at<double>(v, u) = image.at(u, v);
  return m;
}

FloatImage fromMat64(const cv::Mat& m)
{
  FloatImage out(m.cols, m.rows);
  for (int v = 0; v < m.rows; ++v)
    for (int u = 0; u < m.cols; ++u) {
      double x = std::clamp(m.at<double>(v, u), 0.0, 1.0);
      if (x < 1e-9)
        x = 0;
      else if (x > 1 - 1e-9)
        x = 1;
      out.at(u, v) = static_cast<float>(x);
    }
  return out;
}

} // namespace

MaskBlur parseMaskBlur(const std::string& name)
{
  if (name == "none")
    return MaskBlur::None;
  if (name == "mean")
    return MaskBlur::Mean;
  if (name == "gaussian")
    return MaskBlur::Gaussian;
  if (name == "median")
    return MaskBlur::Median;
  throw Error("blur: unknown kind '" + name + "' (none, mean, gaussian or median)");
}

std::string maskBlurName(MaskBlur blur)
{
  switch (blur) {
  case MaskBlur::None:
    return "none";
  case MaskBlur::Mean:
    return "mean";
  case MaskBlur::Gaussian:
    return "gaussian";
  case MaskBlur::Median:
    return "median";
  }
  return "none";
}

FloatImage polygonMask(const std::vector<Eigen::Vector2d>& polygon, int width, int height)
{
  if (width < 1 || height < 1)
    throw Error("mask: window size " + std::to_string(width) + " x " + std::to_string(height) + " is empty");
  if (polygon.size() < 3)
    throw Error("mask: the polygon has " + std::to_string(polygon.size()) + " vertices, at least 3 are needed");
  constexpr int shift = 8; // fractional bits of the vertices
  std::vector<cv::Point> pts;
  for (const Eigen::Vector2d& p : polygon) {
    if (!p.allFinite() || std::abs(p.x()) > 1e6 || std::abs(p.y()) > 1e6)
      throw Error("mask: polygon vertex (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                  ") is not a usable window position");
    // OpenCV's pixel (i, j) is centred on integer coordinates; ours covers [i, i + 1).
    pts.emplace_back(static_cast<int>(std::lround((p.x() - 0.5) * (1 << shift))),
                     static_cast<int>(std::lround((p.y() - 0.5) * (1 << shift))));
  }
  cv::Mat m = cv::Mat::zeros(height, width, CV_8U);
  const cv::Point* first = pts.data();
  const int n = static_cast<int>(pts.size());
  cv::fillPoly(m, &first, &n, 1, cv::Scalar(255), cv::LINE_8, shift);
  FloatImage out(width, height);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
      out.at(u, v) = m.at<std::uint8_t>(v, u) ? 1.f : 0.f;
  return out;
}

FloatImage readMaskImage(const std::filesystem::path& path)
{
  if (!std::filesystem::is_regular_file(path))
    throw Error("mask image " + path.string() + ": no such file");
  const cv::Mat raw = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (raw.empty())
    throw Error("mask image " + path.string() + ": not an image OpenCV can read");
  if (raw.depth() != CV_8U && raw.depth() != CV_16U)
    throw Error("mask image " + path.string() + ": only 8- or 16-bit images are masks");
  const double scale = raw.depth() == CV_8U ? 255.0 : 65535.0;
  cv::Mat grey;
  if (raw.channels() == 1) {
    grey = raw;
  } else if (raw.channels() == 3 || raw.channels() == 4) {
    cv::Mat c;
    raw.convertTo(c, CV_64F);
    std::vector<cv::Mat> ch;
    cv::split(c, ch);
    grey = 0.114 * ch[0] + 0.587 * ch[1] + 0.299 * ch[2]; // OpenCV stores B, G, R
  } else {
    throw Error("mask image " + path.string() + ": " + std::to_string(raw.channels()) + " channels");
  }
  cv::Mat g64;
  grey.convertTo(g64, CV_64F, 1.0 / scale);
  return fromMat64(g64);
}

void writeMaskImage(const FloatImage& image, const std::filesystem::path& png)
{
  cv::Mat m(image.rows, image.columns, CV_8U);
  for (int v = 0; v < image.rows; ++v)
    for (int u = 0; u < image.columns; ++u)
      m.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(std::lround(std::clamp(image.at(u, v), 0.f, 1.f) * 255));
  writeThroughTemporary(png, [&](const std::filesystem::path& tmp) { return cv::imwrite(tmp.string(), m); });
}

FloatImage blurMask(const FloatImage& mask, MaskBlur blur, int kernel, int iterations)
{
  if (mask.empty())
    throw Error("blur: the mask is empty");
  if (blur == MaskBlur::None || iterations == 0)
    return fromMat64(toMat64(mask));
  if (kernel < 3 || kernel % 2 == 0 || kernel > 255)
    throw Error("blur: kernel size " + std::to_string(kernel) + " must be odd, 3 to 255");
  if (iterations < 0 || iterations > 1000)
    throw Error("blur: iterations " + std::to_string(iterations) + " must be 0 to 1000");
  cv::Mat m = toMat64(mask);
  if (blur == MaskBlur::Median) {
    cv::Mat m8;
    m.convertTo(m8, CV_8U, 255.0);
    for (int i = 0; i < iterations; ++i)
      cv::medianBlur(m8, m8, kernel); // replicates the border
    m8.convertTo(m, CV_64F, 1.0 / 255.0);
    return fromMat64(m);
  }
  const cv::Size k(kernel, kernel);
  for (int i = 0; i < iterations; ++i) {
    if (blur == MaskBlur::Mean)
      cv::blur(m, m, k, cv::Point(-1, -1), cv::BORDER_REPLICATE);
    else
      cv::GaussianBlur(m, m, k, 0, 0, cv::BORDER_REPLICATE);
  }
  return fromMat64(m);
}

double sampleAtTexture(const FloatImage& image, double s, double t)
{
  if (image.empty() || !(s >= 0 && s <= 1 && t >= 0 && t <= 1))
    return 0;
  // Nested linear interpolation x + a (y - x): equal neighbours give exactly their value, so
  // a region of weight 1 moves by exactly D and one of weight 0 not at all.
  const double u = std::clamp(s * image.columns - 0.5, 0.0, image.columns - 1.0);
  const double v = std::clamp((1 - t) * image.rows - 0.5, 0.0, image.rows - 1.0);
  const int u0 = static_cast<int>(u), v0 = static_cast<int>(v);
  const int u1 = std::min(u0 + 1, image.columns - 1), v1 = std::min(v0 + 1, image.rows - 1);
  const double a = u - u0, b = v - v0;
  auto lerp = [](double x, double y, double w) { return x == y ? x : x + w * (y - x); };
  return lerp(lerp(image.at(u0, v0), image.at(u1, v0), a), lerp(image.at(u0, v1), image.at(u1, v1), a), b);
}

} // namespace tagmesh
