#pragma once
// Private FFT helpers for the tag analysis (OpenCV's DFT): an image padded by reflection to a
// fast size, its spectrum, frequency-domain filtering and the way back.
#include "tagmesh/segmentation/FloatImage.h"

#include <opencv2/core.hpp>

#include <functional>

namespace tagmesh::detail {

struct Spectrum {
  cv::Mat F;          ///< CV_32FC2, padded size
  int columns = 0;    ///< original image size
  int rows = 0;
  int pad = 0;        ///< reflected margin on the top and left
  /// Signed frequency (cycles per pixel) of DFT index k along an axis of length n.
  static double frequency(int k, int n) { return (k <= n / 2 ? k : k - n) / static_cast<double>(n); }
};

/// Reflect-padded (by `pad` pixels, then to a fast DFT size) spectrum of `image`.
Spectrum forwardSpectrum(const FloatImage& image, int pad);

/// The inverse DFT of `s.F * H(fu, fv)` cropped back to the image: complex (re, im).
void filteredInverse(const Spectrum& s, const std::function<float(double fu, double fv)>& H, cv::Mat& re, cv::Mat& im);

FloatImage toFloatImage(const cv::Mat& m);
cv::Mat toMat(const FloatImage& image);

} // namespace tagmesh::detail
