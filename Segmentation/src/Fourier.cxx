#include "Fourier.h"

#include <opencv2/imgproc.hpp>

#include <opencv2/core.hpp>

namespace tagmesh::detail {

cv::Mat toMat(const FloatImage& image)
{
  return cv::Mat(image.rows, image.columns, CV_32F, const_cast<float*>(image.data.data())).clone();
}

FloatImage toFloatImage(const cv::Mat& m)
{
  FloatImage out(m.cols, m.rows);
  cv::Mat view(m.rows, m.cols, CV_32F, out.data.data());
  m.convertTo(view, CV_32F);
  return out;
}

Spectrum forwardSpectrum(const FloatImage& image, int pad)
{
  Spectrum s;
  s.columns = image.columns;
  s.rows = image.rows;
  pad = std::min({pad, image.columns - 1, image.rows - 1});
  s.pad = std::max(pad, 0);
  const int w = cv::getOptimalDFTSize(image.columns + 2 * s.pad);
  const int h = cv::getOptimalDFTSize(image.rows + 2 * s.pad);
  cv::Mat padded;
  cv::copyMakeBorder(toMat(image), padded, s.pad, h - image.rows - s.pad, s.pad, w - image.columns - s.pad,
                     cv::BORDER_REFLECT_101);
  cv::dft(padded, s.F, cv::DFT_COMPLEX_OUTPUT);
  return s;
}

void filteredInverse(const Spectrum& s, const std::function<float(double, double)>& H, cv::Mat& re, cv::Mat& im)
{
  cv::Mat G(s.F.size(), CV_32FC2);
  const int w = s.F.cols, h = s.F.rows;
  for (int y = 0; y < h; ++y) {
    const double fv = Spectrum::frequency(y, h);
    const cv::Vec2f* src = s.F.ptr<cv::Vec2f>(y);
    cv::Vec2f* dst = G.ptr<cv::Vec2f>(y);
    for (int x = 0; x < w; ++x) {
      const float g = H(Spectrum::frequency(x, w), fv);
      dst[x] = src[x] * g;
    }
  }
  cv::Mat out;
  cv::dft(G, out, cv::DFT_INVERSE | cv::DFT_SCALE | cv::DFT_COMPLEX_OUTPUT);
  cv::Mat parts[2];
  cv::split(out(cv::Rect(s.pad, s.pad, s.columns, s.rows)), parts);
  re = parts[0].clone();
  im = parts[1].clone();
}

} // namespace tagmesh::detail
