#include "tagmesh/phantom/ImageSynthesis.h"

#include "tagmesh/phantom/Random.h"

#include <algorithm>
#include <cmath>

namespace tagmesh::phantom {

namespace {

// The slice profile's mean signal at in-plane point p. Refined: 4 of the slab's twelfths, the
// outermost two and two in the middle, and where they differ (a boundary crosses the slab)
// all 12, so the partial volume follows where the boundary crosses to a twelfth of the slab.
// Quarters: the middles of its quarters, which make every boundary within a quarter of the
// slab look alike (and miss the outer eighths).
double slabMean(const Anatomy& anatomy, const ImagingPlan& plan, const PlannedSlice& slice, double t,
                const Eigen::Vector3d& p, const Eigen::Vector3d& n, bool refined)
{
  const auto at = [&](int j, int heights) {
    return anatomy.signal(p + ((j + 0.5) / heights - 0.5) * slice.geometry.thickness * n, t, plan, slice);
  };
  if (!refined)
    return (at(0, 4) + at(1, 4) + at(2, 4) + at(3, 4)) / 4;
  constexpr double kSpread = 0.01; // 10 grey levels, under the noise at any SNR up to 30
  double coarse = 0, lo = 1e300, hi = -1e300;
  for (int j : {0, 4, 7, 11}) {
    const double s = at(j, 12);
    coarse += s, lo = std::min(lo, s), hi = std::max(hi, s);
  }
  if (hi - lo <= kSpread)
    return coarse / 4;
  double rest = 0;
  for (int j : {1, 2, 3, 5, 6, 8, 9, 10})
    rest += at(j, 12);
  return (coarse + rest) / 12;
}

} // namespace

std::vector<double> renderSignal(const Anatomy& anatomy, const ImagingPlan& plan, const PlannedSlice& slice, double t,
                                 bool refinedSlab)
{
  const SliceGeometry& g = slice.geometry;
  constexpr int kInPlane = 2;
  const Eigen::Vector3d n = g.normal();
  std::vector<double> out(static_cast<std::size_t>(g.columns) * g.rows);
  for (int v = 0; v < g.rows; ++v)
    for (int u = 0; u < g.columns; ++u) {
      double sum = 0;
      for (int b = 0; b < kInPlane; ++b)
        for (int a = 0; a < kInPlane; ++a)
          sum += slabMean(anatomy, plan, slice, t,
                          g.toPatient(u + (a + 0.5) / kInPlane - 0.5, v + (b + 0.5) / kInPlane - 0.5), n, refinedSlab);
      out[static_cast<std::size_t>(v) * g.columns + u] = sum / (kInPlane * kInPlane);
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
