#include "tagmesh/segmentation/TagSpectrum.h"

#include "Fourier.h"
#include "tagmesh/segmentation/Error.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace tagmesh {
namespace {

struct Peak {
  double fu = 0, fv = 0, value = 0, ratio = 0;
};

// Median magnitude over the ring |f| in [0.8, 1.25] * radius (the background of a peak).
double ringMedian(const cv::Mat& mag, double radius)
{
  std::vector<float> ring;
  const int w = mag.cols, h = mag.rows;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double r = std::hypot(detail::Spectrum::frequency(x, w), detail::Spectrum::frequency(y, h));
      if (r >= 0.8 * radius && r <= 1.25 * radius)
        ring.push_back(mag.at<float>(y, x));
    }
  if (ring.empty())
    return 1e-30;
  std::nth_element(ring.begin(), ring.begin() + ring.size() / 2, ring.end());
  return std::max(1e-30, static_cast<double>(ring[ring.size() / 2]));
}

double lineAngle(double fu, double fv)
{
  double a = std::atan2(fv, fu) * 180.0 / M_PI - 90.0;
  a = std::fmod(a, 180.0);
  return a < 0 ? a + 180.0 : a;
}

double lineAngleDifference(double a, double b)
{
  const double d = std::fmod(std::abs(a - b), 180.0);
  return std::min(d, 180.0 - d);
}

} // namespace

TagSpectrumEstimate estimateTagFamilies(const FloatImage& image, const TagSpectrumOptions& o)
{
  if (image.columns < 16 || image.rows < 16)
    throw Error("tag spectrum: image smaller than 16 x 16 pixels");
  // Mean removed and a Hann window, so the image border does not make a cross in the spectrum.
  cv::Mat m = detail::toMat(image);
  m -= cv::mean(m)[0];
  cv::Mat window;
  cv::createHanningWindow(window, m.size(), CV_32F);
  m = m.mul(window);
  cv::Mat F;
  cv::dft(m, F, cv::DFT_COMPLEX_OUTPUT);
  cv::Mat parts[2], mag;
  cv::split(F, parts);
  cv::magnitude(parts[0], parts[1], mag);
  const int w = mag.cols, h = mag.rows;
  const double fmin = 1.0 / o.maxSpacing, fmax = 1.0 / o.minSpacing;

  std::vector<Peak> peaks; // local maxima in the band, upper half plane
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double fu = detail::Spectrum::frequency(x, w), fv = detail::Spectrum::frequency(y, h);
      const double r = std::hypot(fu, fv);
      if (r < fmin || r > fmax || fv < 0 || (fv == 0 && fu < 0))
        continue;
      const float c = mag.at<float>(y, x);
      bool isMax = true;
      for (int dy = -1; dy <= 1 && isMax; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if ((dx || dy) && mag.at<float>((y + dy + h) % h, (x + dx + w) % w) > c) {
            isMax = false;
            break;
          }
      if (!isMax)
        continue;
      // Sub-bin position by a parabola through the neighbours along each axis.
      auto refine = [](float a, float b, float cc) {
        const double d = a - 2 * b + cc;
        return std::abs(d) > 1e-12 ? std::clamp(0.5 * (a - cc) / d, -0.5, 0.5) : 0.0;
      };
      const double ox = refine(mag.at<float>(y, (x + w - 1) % w), c, mag.at<float>(y, (x + 1) % w));
      const double oy = refine(mag.at<float>((y + h - 1) % h, x), c, mag.at<float>((y + 1) % h, x));
      peaks.push_back({fu + ox / w, fv + oy / h, c, 0});
    }
  std::sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) { return a.value > b.value; });
  TagSpectrumEstimate est;
  if (peaks.empty())
    return est;
  Peak first = peaks.front();
  first.ratio = first.value / ringMedian(mag, std::hypot(first.fu, first.fv));
  est.peakRatios.push_back(first.ratio);
  if (first.ratio < o.minPeakRatio)
    return est;
  const double r1 = std::hypot(first.fu, first.fv);
  const double a1 = lineAngle(first.fu, first.fv);
  est.families.push_back({1.0 / r1, a1});
  for (const Peak& p : peaks) {
    const double r = std::hypot(p.fu, p.fv);
    if (r < 0.7 * r1 || r > 1.4 * r1 || lineAngleDifference(lineAngle(p.fu, p.fv), a1) < o.minAngleBetween)
      continue;
    const double ratio = p.value / ringMedian(mag, r);
    est.peakRatios.push_back(ratio);
    if (p.value >= o.secondFamilyRatio * first.value && ratio >= o.minPeakRatio)
      est.families.push_back({1.0 / r, lineAngle(p.fu, p.fv)});
    break;
  }
  return est;
}

} // namespace tagmesh
