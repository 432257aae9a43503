#include "tagmesh/deformation/QualityReport.h"

#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/OutputStage.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>

namespace tagmesh {

void writeQualityHistogramCsv(const QualitySeries& series, int bins, const std::filesystem::path& path)
{
  std::vector<std::string> header = {"bin_low", "bin_high"};
  std::vector<QualityStats> stats;
  for (const auto& [name, r] : series) {
    header.push_back(name);
    stats.push_back(qualityStats(r, bins));
  }
  CsvTable t(header);
  for (int b = 0; b < bins; ++b) {
    std::vector<std::string> row = {formatNumber(static_cast<double>(b) / bins, 4),
                                    formatNumber(static_cast<double>(b + 1) / bins, 4)};
    for (const auto& s : stats)
      row.push_back(std::to_string(s.histogram[b]));
    t.addRow(row);
  }
  t.write(path);
}

void writeQualityHistogramPng(const QualitySeries& series, int bins, const std::filesystem::path& path)
{
  if (series.empty())
    throw Error("quality histogram: nothing to draw");
  const int W = 640, H = 400, left = 60, right = 20, top = 30, bottom = 50;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  std::vector<std::vector<double>> frac;
  double peak = 0;
  for (const auto& [name, r] : series) {
    const QualityStats s = qualityStats(r, bins);
    std::vector<double> f(bins);
    for (int b = 0; b < bins; ++b)
      peak = std::max(peak, f[b] = static_cast<double>(s.histogram[b]) / r.size());
    frac.push_back(f);
  }
  const cv::Scalar colours[] = {{200, 90, 30}, {40, 40, 220}, {40, 160, 40}, {150, 60, 150}};
  const double bw = static_cast<double>(W - left - right) / bins;
  const double sw = bw / (series.size() + 1);
  for (std::size_t s = 0; s < series.size(); ++s)
    for (int b = 0; b < bins; ++b) {
      const double h = (H - top - bottom) * frac[s][b] / peak;
      const int x0 = static_cast<int>(left + b * bw + (s + 0.5) * sw);
      cv::rectangle(img, cv::Point(x0, H - bottom - static_cast<int>(h)), cv::Point(static_cast<int>(x0 + sw) - 1, H - bottom),
                    colours[s % 4], cv::FILLED);
    }
  cv::line(img, {left, H - bottom}, {W - right, H - bottom}, cv::Scalar(0, 0, 0));
  cv::line(img, {left, top}, {left, H - bottom}, cv::Scalar(0, 0, 0));
  for (int k = 0; k <= 10; k += 2) {
    const int x = static_cast<int>(left + k * (W - left - right) / 10.0);
    char label[8];
    std::snprintf(label, sizeof label, "%.1f", k / 10.0);
    cv::putText(img, label, {x - 10, H - bottom + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0));
  }
  cv::putText(img, "radius ratio 2r/R", {W / 2 - 60, H - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0));
  char peakLabel[32];
  std::snprintf(peakLabel, sizeof peakLabel, "%.0f%%", 100 * peak);
  cv::putText(img, peakLabel, {8, top + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0));
  for (std::size_t s = 0; s < series.size(); ++s) {
    const QualityStats q = qualityStats(series[s].second, bins);
    char text[128];
    std::snprintf(text, sizeof text, "%s: mean %.3f, min %.3f", series[s].first.c_str(), q.mean, q.min);
    const cv::Point p(left + 10, top + 5 + 18 * static_cast<int>(s));
    cv::rectangle(img, p + cv::Point(0, -10), p + cv::Point(12, 0), colours[s % 4], cv::FILLED);
    cv::putText(img, text, p + cv::Point(18, 0), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0));
  }
  writeThroughTemporary(path, [&img](const std::filesystem::path& tmp) { return cv::imwrite(tmp.string(), img); });
}

} // namespace tagmesh
