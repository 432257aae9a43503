#pragma once
// The grayscale weight image of texture deformation: a region selected on screen (a polygon
// in window pixels) drawn into a mask, blurred into a smooth field of weights in [0, 1], and
// sampled at texture coordinates. Images are FloatImage, row 0 at the top of the window (as
// a picture is stored); window pixel (x, y) has its origin at the top-left corner, x to the
// right, y down, and pixel i covers [i, i + 1).
#include "tagmesh/segmentation/FloatImage.h"

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace tagmesh {

enum class MaskBlur { None, Mean, Gaussian, Median };

/// "none", "mean", "gaussian", "median" (throws Error naming the value otherwise).
MaskBlur parseMaskBlur(const std::string& name);
std::string maskBlurName(MaskBlur blur);

/// width x height mask, 1 on the polygon (at least 3 window-pixel vertices), 0 elsewhere;
/// filled with OpenCV (vertices at 1/256 pixel), which includes the outline: the pixels whose
/// centres lie inside or within about half a pixel of the polygon.
FloatImage polygonMask(const std::vector<Eigen::Vector2d>& polygon, int width, int height);

/// A mask drawn elsewhere (PNG, ...): grey levels scaled to [0, 1]; a colour image is turned
/// into luminance first (0.299 R + 0.587 G + 0.114 B).
FloatImage readMaskImage(const std::filesystem::path& path);
/// Writes a [0, 1] image as an 8-bit grey PNG (atomically).
void writeMaskImage(const FloatImage& image, const std::filesystem::path& png);

/// `iterations` passes of a kernel x kernel blur (odd kernel >= 3; Gaussian sigma from the
/// kernel size as OpenCV chooses it; median on 8-bit levels, as OpenCV needs for kernels over
/// 5), edges replicated. Values within 1e-9 of 0 or 1 (rounding of the passes) are set to 0
/// or 1, so a weight of 1 means exactly the requested displacement.
FloatImage blurMask(const FloatImage& mask, MaskBlur blur, int kernel, int iterations);

/// Bilinear value at texture coordinates (s, t) in [0, 1]^2 (t = 0 the bottom of the
/// window); 0 outside.
double sampleAtTexture(const FloatImage& image, double s, double t);

} // namespace tagmesh
