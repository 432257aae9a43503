#include "tagmesh/segmentation/TagSuppression.h"

#include "Fourier.h"
#include "tagmesh/segmentation/Error.h"

#include <cmath>

namespace tagmesh {
namespace {

struct Notch {
  double u, v, c; ///< centre (cycles/pixel) and -1 / (2 sigma^2)
};

double wrapFrequency(double f) { return f - std::round(f); }

} // namespace

FloatImage suppressTags(const FloatImage& image, const std::vector<TagFamily>& families, double width)
{
  if (image.empty())
    throw Error("tag suppression: empty image");
  if (families.empty())
    return image;
  if (!(width > 0))
    throw Error("tag suppression: notch width must be positive");
  std::vector<Notch> notches;
  std::vector<std::pair<double, double>> k;
  double maxSpacing = 0;
  for (const TagFamily& f : families) {
    double ku, kv;
    waveVector(f, ku, kv);
    k.emplace_back(ku, kv);
    maxSpacing = std::max(maxSpacing, f.spacing);
  }
  auto add = [&](double u, double v, double sigmaOf) {
    const double s = width * sigmaOf;
    for (double sign : {1.0, -1.0})
      notches.push_back({sign * u, sign * v, -0.5 / (s * s)});
  };
  for (const auto& [u, v] : k) {
    const double n = std::hypot(u, v);
    add(u, v, n);
    add(2 * u, 2 * v, n);
  }
  for (std::size_t a = 0; a < k.size(); ++a)
    for (std::size_t b = a + 1; b < k.size(); ++b) {
      const double n = std::min(std::hypot(k[a].first, k[a].second), std::hypot(k[b].first, k[b].second));
      add(k[a].first + k[b].first, k[a].second + k[b].second, n);
      add(k[a].first - k[b].first, k[a].second - k[b].second, n);
    }
  const detail::Spectrum s = detail::forwardSpectrum(image, static_cast<int>(std::ceil(2 * maxSpacing)));
  cv::Mat re, im;
  detail::filteredInverse(
      s,
      [&](double fu, double fv) {
        double h = 1;
        for (const Notch& n : notches) {
          const double du = wrapFrequency(fu - n.u), dv = wrapFrequency(fv - n.v);
          h *= 1 - std::exp(n.c * (du * du + dv * dv));
        }
        return static_cast<float>(h);
      },
      re, im);
  return detail::toFloatImage(re);
}

} // namespace tagmesh
