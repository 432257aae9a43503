// The slice profile of the rendered images against the slab's mean signal over 96 heights:
// where a boundary crosses the slab (the apex, the cap), the refined profile follows it to a
// twelfth of the slab, the quarters only to a quarter.
#include "tagmesh/phantom/Anatomy.h"
#include "tagmesh/phantom/ImageSynthesis.h"
#include "tagmesh/phantom/ImagingPlan.h"
#include "tagmesh/phantom/PhantomStudy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace tagmesh::phantom;

namespace {

// The pixel means of renderSignal's in-plane samples, each over `heights` evenly spaced heights.
std::vector<double> reference(const Anatomy& anatomy, const ImagingPlan& plan, const PlannedSlice& slice, double t,
                              int heights)
{
  const auto& g = slice.geometry;
  std::vector<double> out(static_cast<std::size_t>(g.columns) * g.rows);
  for (int v = 0; v < g.rows; ++v)
    for (int u = 0; u < g.columns; ++u) {
      double sum = 0;
      for (int b = 0; b < 2; ++b)
        for (int a = 0; a < 2; ++a)
          for (int k = 0; k < heights; ++k)
            sum += anatomy.signal(g.toPatient(u + 0.5 * a - 0.25, v + 0.5 * b - 0.25) +
                                      ((k + 0.5) / heights - 0.5) * g.thickness * g.normal(),
                                  t, plan, slice);
      out[static_cast<std::size_t>(v) * g.columns + u] = sum / (4.0 * heights);
    }
  return out;
}

struct Difference {
  double mean = 0, max = 0;
};

Difference difference(const std::vector<double>& a, const std::vector<double>& b)
{
  Difference d;
  for (std::size_t i = 0; i < a.size(); ++i) {
    d.mean += std::abs(a[i] - b[i]) / a.size();
    d.max = std::max(d.max, std::abs(a[i] - b[i]));
  }
  return d;
}

} // namespace

TEST(ImageSynthesis, TheSliceProfileFollowsABoundaryThroughTheSlabToATwelfthOfIt)
{
  for (const std::uint64_t seed : {3, 8}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    PhantomOptions o;
    o.seed = seed;
    o.saSlices = 9; // SA08 the apex of the cavity, SA09 the cap: boundaries oblique to the slab
    o.frames = 2;
    o.matrix = 96;
    o.pixelSize = 2.0;
    const SubjectHeart h = makeSubject(o);
    const ImagingPlan plan = planImaging(h, o);
    const Anatomy anatomy(h, o);
    for (const PlannedSlice& s : plan.slices) {
      if (s.name != "SA08" && s.name != "SA09")
        continue;
      SCOPED_TRACE(s.name);
      const std::vector<double> truth = reference(anatomy, plan, s, 0.0, 96);
      const Difference refined = difference(renderSignal(anatomy, plan, s, 0.0, true), truth);
      const Difference quarters = difference(renderSignal(anatomy, plan, s, 0.0, false), truth);
      // Half a twelfth of the largest step (fat 0.9 to lung 0.05) is 0.035; half a quarter's,
      // 0.11. Measured: refined 0.018-0.023 at most, 0.0004 on average; quarters 0.043-0.057
      // and 0.0010-0.0012.
      EXPECT_LT(refined.max, 0.035);
      EXPECT_GT(quarters.max, 0.035);
      EXPECT_LT(refined.mean, 0.5 * quarters.mean);
    }
  }
}
