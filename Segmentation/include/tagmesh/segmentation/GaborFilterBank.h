#pragma once
// Tag analysis by a bank of complex Gabor filters applied in the Fourier domain (after Qian,
// Metaxas and Axel). Each tag family is a stripe pattern whose wave vector (across the lines)
// is k = (-sin a, cos a) / spacing in pixel units. Tags move with the muscle, so the bank
// sweeps spacing and angle around the nominal values and keeps, per pixel, the filter with
// the largest response. The phase of that response is pi on the dark tag centre lines.
#include "tagmesh/segmentation/FloatImage.h"

#include <vector>

namespace tagmesh {

/// One family of parallel tag lines, in pixel units.
struct TagFamily {
  double spacing = 0; ///< pixels between tag lines
  double angle = 0;   ///< degrees, direction of the lines from +u (columns) towards +v (rows)
};

struct GaborBankOptions {
  double spacingRange = 0.25; ///< sweep spacing over nominal * (1 +/- range)
  int spacingSteps = 5;
  double angleRange = 10.0;   ///< sweep angle over nominal +/- range, degrees
  int angleSteps = 5;
  double sigmaFactor = 0.6;   ///< spatial Gaussian sigma = factor * spacing
};

struct TagFamilyResponse {
  TagFamily nominal;
  FloatImage real, imag;      ///< complex response of the best filter per pixel
  FloatImage magnitude;       ///< |response|
  FloatImage phase;           ///< arg(response) in (-pi, pi]; tag centres at +/- pi
  FloatImage waveU, waveV;    ///< wave vector of the best filter per pixel, cycles per pixel
  FloatImage centreLines;     ///< 1 within half a pixel of a tag centre line, else 0
};

/// Responses of the bank to `image` for each family. Throws Error for an empty image or a
/// family with a spacing under 2 pixels (beyond the sampling limit).
std::vector<TagFamilyResponse> gaborTagResponses(const FloatImage& image, const std::vector<TagFamily>& families,
                                                 const GaborBankOptions& options = {});

/// Wave vector (cycles per pixel) of a family.
inline void waveVector(const TagFamily& f, double& ku, double& kv)
{
  const double a = f.angle * 3.14159265358979323846 / 180.0;
  ku = -std::sin(a) / f.spacing;
  kv = std::cos(a) / f.spacing;
}

} // namespace tagmesh
