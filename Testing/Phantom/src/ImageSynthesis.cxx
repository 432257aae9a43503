#include "tagmesh/phantom/ImageSynthesis.h"

#include "tagmesh/phantom/Random.h"

#include <algorithm>
#include <cmath>

namespace tagmesh::phantom {

std::vector<double> renderSignal(const Anatomy& anatomy, const ImagingPlan& plan, const PlannedSlice& slice, double t)
{
  const SliceGeometry& g = slice.geometry;
  constexpr int kInPlane = 2, kThrough = 4;
  const Eigen::Vector3d n = g.normal();
  std::vector<double> out(static_cast<std::size_t>(g.columns) * g.rows);
  for (int v = 0; v < g.rows; ++v)
    for (int u = 0; u < g.columns; ++u) {
      double sum = 0;
      for (int b = 0; b < kInPlane; ++b)
        for (int a = 0; a < kInPlane; ++a) {
          const Eigen::Vector3d p = g.toPatient(u + (a + 0.5) / kInPlane - 0.5, v + (b + 0.5) / kInPlane - 0.5);
          for (int k = 0; k < kThrough; ++k) {
            const double w = ((k + 0.5) / kThrough - 0.5) * g.thickness;
            sum += anatomy.signal(p + w * n, t, plan, slice);
          }
        }
      out[static_cast<std::size_t>(v) * g.columns + u] = sum / (kInPlane * kInPlane * kThrough);
    }
  return out;
}

std::vector<std::uint16_t> addNoiseAndQuantize(const std::vector<double>& signal, double snr, std::uint64_t seed,
                                               Contrast contrast)
{
  Random rng(seed);
  const double sigma = tissueSignal(Tissue::Myocardium, contrast).signal / snr;
  std::vector<std::uint16_t> out(signal.size());
  for (std::size_t i = 0; i < signal.size(); ++i) {
    const double re = signal[i] + sigma * rng.normal();
    const double im = sigma * rng.normal();
    const double mag = std::sqrt(re * re + im * im) * kIntensityScale;
    out[i] = static_cast<std::uint16_t>(std::clamp(std::lround(mag), 0L, 4095L));
  }
  return out;
}

} // namespace tagmesh::phantom
