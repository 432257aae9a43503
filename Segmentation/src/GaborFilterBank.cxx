#include "tagmesh/segmentation/GaborFilterBank.h"

#include "Fourier.h"
#include "tagmesh/segmentation/Error.h"

#include <cmath>
#if defined(__SSE2__) || defined(_M_X64) || (defined(_M_IX86_FP) && _M_IX86_FP >= 2)
#define TAGMESH_FLUSH_SUBNORMALS 1
#include <pmmintrin.h>
#endif

namespace tagmesh {

std::vector<TagFamilyResponse> gaborTagResponses(const FloatImage& image, const std::vector<TagFamily>& families,
                                                 const GaborBankOptions& o)
{
  if (image.empty())
    throw Error("Gabor tag analysis: empty image");
  if (o.spacingSteps < 1 || o.angleSteps < 1 || o.sigmaFactor <= 0 || o.spacingRange < 0 || o.spacingRange >= 1)
    throw Error("Gabor tag analysis: invalid filter bank options");
  double maxSpacing = 0;
  for (const TagFamily& f : families) {
    if (!(f.spacing >= 2.0) || !std::isfinite(f.angle))
      throw Error("Gabor tag analysis: tag spacing " + std::to_string(f.spacing) +
                  " pixels is below the sampling limit of 2 pixels");
    maxSpacing = std::max(maxSpacing, f.spacing * (1 + o.spacingRange));
  }
#if defined(TAGMESH_FLUSH_SUBNORMALS)
  // Subnormal floats (the Gaussian's far tail in the frequency domain, the all but zero
  // response beyond a wall the modulation was confined to: WallConfinement.h) would take the
  // slow path of every operation.
  struct FlushSubnormals {
    unsigned int saved = _mm_getcsr();
    FlushSubnormals() { _mm_setcsr(saved | _MM_FLUSH_ZERO_ON | _MM_DENORMALS_ZERO_ON); }
    ~FlushSubnormals() { _mm_setcsr(saved); }
  } flush;
#endif
  const detail::Spectrum spectrum = detail::forwardSpectrum(image, static_cast<int>(std::ceil(2 * maxSpacing)));
  std::vector<TagFamilyResponse> out;
  for (const TagFamily& nominal : families) {
    TagFamilyResponse r;
    r.nominal = nominal;
    const int w = image.columns, h = image.rows;
    r.real = r.imag = r.magnitude = r.phase = r.waveU = r.waveV = r.centreLines = FloatImage(w, h);
    for (int si = 0; si < o.spacingSteps; ++si) {
      const double ts = o.spacingSteps == 1 ? 0.0 : -1.0 + 2.0 * si / (o.spacingSteps - 1);
      for (int ai = 0; ai < o.angleSteps; ++ai) {
        const double ta = o.angleSteps == 1 ? 0.0 : -1.0 + 2.0 * ai / (o.angleSteps - 1);
        TagFamily f{nominal.spacing * (1 + ts * o.spacingRange), nominal.angle + ta * o.angleRange};
        double ku, kv;
        waveVector(f, ku, kv);
        // Gaussian of spatial sigma s has frequency sigma 1 / (2 pi s).
        const double sf = 1.0 / (2 * M_PI * o.sigmaFactor * f.spacing);
        const double c = -0.5 / (sf * sf);
        cv::Mat re, im;
        detail::filteredInverse(
            spectrum,
            [&](double fu, double fv) {
              const double du = fu - ku, dv = fv - kv;
              return static_cast<float>(std::exp(c * (du * du + dv * dv)));
            },
            re, im);
        for (int y = 0; y < h; ++y) {
          const float* pr = re.ptr<float>(y);
          const float* pi = im.ptr<float>(y);
          for (int x = 0; x < w; ++x) {
            const float m = std::sqrt(pr[x] * pr[x] + pi[x] * pi[x]); // no overflow to guard against here
            if (m > r.magnitude.at(x, y) || (si == 0 && ai == 0)) {
              r.magnitude.at(x, y) = m;
              r.real.at(x, y) = pr[x];
              r.imag.at(x, y) = pi[x];
              r.waveU.at(x, y) = static_cast<float>(ku);
              r.waveV.at(x, y) = static_cast<float>(kv);
            }
          }
        }
      }
    }
    for (std::size_t i = 0; i < r.phase.data.size(); ++i) {
      r.phase.data[i] = std::atan2(r.imag.data[i], r.real.data[i]);
      // Distance to the nearest centre line, in pixels: (pi - |phase|) / (2 pi |k|).
      const double k = std::hypot(r.waveU.data[i], r.waveV.data[i]);
      const double d = (M_PI - std::abs(r.phase.data[i])) / (2 * M_PI * k);
      r.centreLines.data[i] = d <= 0.5 ? 1.f : 0.f;
    }
    out.push_back(std::move(r));
  }
  return out;
}

} // namespace tagmesh
