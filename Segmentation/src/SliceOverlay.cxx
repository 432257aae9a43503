#include "tagmesh/segmentation/SliceOverlay.h"

#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/OutputStage.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <map>

namespace tagmesh {

void writeSliceOverlay(const SliceImage& image, int frame, const std::string& sliceName,
                       const std::vector<ContourPoint>& contours, const std::vector<MarkerPoint>& markers,
                       const std::filesystem::path& png, const OverlayOptions& options)
{
  if (frame < 0 || frame >= image.frameCount())
    throw Error("overlay of slice " + sliceName + ": frame " + std::to_string(frame) + " out of range");
  const SliceGeometry& g = image.geometry;
  const auto& px = image.frames[frame];
  // Window: 0 .. 99.5th percentile, so that a few bright pixels do not darken the picture.
  std::vector<std::uint16_t> sorted(px.begin(), px.end());
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() * 995 / 1000, sorted.end());
  const double top = std::max<double>(1, sorted[sorted.size() * 995 / 1000]);
  cv::Mat gray(g.rows, g.columns, CV_8UC1);
  for (int v = 0; v < g.rows; ++v)
    for (int u = 0; u < g.columns; ++u)
      gray.at<std::uint8_t>(v, u) = cv::saturate_cast<std::uint8_t>(255.0 * image.at(frame, u, v) / top);
  const int s = std::max(1, options.scale);
  cv::Mat big, color;
  cv::resize(gray, big, cv::Size(), s, s, cv::INTER_NEAREST);
  cv::cvtColor(big, color, cv::COLOR_GRAY2BGR);
  // Pixel centre (u, v) sits at output pixel (u + 0.5) * s.
  auto toCv = [&](const Eigen::Vector3d& x) {
    const Eigen::Vector3d p = g.toPixel(x);
    return cv::Point2d((p[0] + 0.5) * s, (p[1] + 0.5) * s);
  };
  std::map<std::string, std::vector<std::pair<int, cv::Point2d>>> curves;
  for (const auto& c : contours)
    if (c.slice == sliceName && c.frame == frame)
      curves[c.label].push_back({c.index, toCv(c.x)});
  for (auto& [label, pts] : curves) {
    std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<cv::Point> poly;
    constexpr int shift = 4; // sub-pixel drawing
    for (const auto& p : pts)
      poly.emplace_back(cvRound(p.second.x * (1 << shift)), cvRound(p.second.y * (1 << shift)));
    const double gap = cv::norm(pts.front().second - pts.back().second);
    double step = 0;
    for (std::size_t k = 1; k < pts.size(); ++k)
      step = std::max(step, cv::norm(pts[k].second - pts[k - 1].second));
    const bool closed = pts.size() > 2 && gap <= 2 * step;
    const cv::Scalar col = label == "endo" ? cv::Scalar(60, 60, 255) : cv::Scalar(60, 220, 60);
    cv::polylines(color, poly, closed, col, 1, cv::LINE_AA, shift);
  }
  for (const auto& m : markers)
    if (m.slice == sliceName && m.frame == frame) {
      const cv::Point2d c = toCv(m.x);
      const double r = 0.8 * s;
      cv::line(color, c - cv::Point2d(r, 0), c + cv::Point2d(r, 0), cv::Scalar(0, 230, 255), 1, cv::LINE_AA);
      cv::line(color, c - cv::Point2d(0, r), c + cv::Point2d(0, r), cv::Scalar(0, 230, 255), 1, cv::LINE_AA);
    }
  if (!options.title.empty())
    cv::putText(color, options.title, cv::Point(6, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1,
                cv::LINE_AA);
  writeThroughTemporary(png, [&color](const std::filesystem::path& tmp) { return cv::imwrite(tmp.string(), color); });
}

} // namespace tagmesh
