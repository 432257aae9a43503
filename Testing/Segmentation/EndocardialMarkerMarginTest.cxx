// After end-diastole, grid markers within a third of a pixel of the endocardium found are more
// often false than true: a crossing in the blood just past the wall, its tags faded, is placed
// in the wall.
// They are not written; precision rises, recall falls by little. ExampleData, over all frames,
// paired with the truth's within 3 mm.
#include "tagmesh/segmentation/Contour2D.h"
#include "tagmesh/segmentation/SegmentStudy.h"
#include "tagmesh/segmentation/SegmentationAgreement.h"
#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>

#include <map>
#include <utility>

using namespace tagmesh;

namespace {

struct Counts {
  int reference = 0, result = 0, matched = 0;
  double recall() const { return double(matched) / reference; }
  double precision() const { return double(matched) / result; }
};

Counts score(const std::vector<MarkerPoint>& result, const std::vector<MarkerPoint>& truth, double radiusPx)
{
  Counts c;
  for (const MarkerAgreement& a : compareMarkers(result, truth, radiusPx)) {
    c.reference += a.reference;
    c.result += a.result;
    c.matched += a.matched;
  }
  return c;
}

// Each slice frame's endocardium as a contour in pixels.
std::map<std::pair<std::string, int>, Contour2D> endocardia(const std::vector<ContourPoint>& contours)
{
  std::map<std::pair<std::string, int>, Contour2D> out;
  for (const ContourPoint& p : contours)
    if (p.label == "endo")
      out[{p.slice, p.frame}].points.emplace_back(p.u, p.v);
  return out;
}

} // namespace

TEST(EndocardialMarkerMargin, MarkersWithinItAreMoreOftenFalseAndLeavingThemOutRaisesPrecision)
{
  const Study study = loadStudy(test::kExampleStudy);
  const std::vector<MarkerPoint> truth = readMarkers(test::kExampleStudy / "truth/markers.csv");
  const double radius = 3.0 / study.slices.front().image.geometry.pixelMm();
  SegmentationOptions without;
  without.endocardialMarkerMargin = 0;
  const StudySegmentation all = segmentStudy(study, without);
  const auto endo = endocardia(all.contours);
  std::vector<MarkerPoint> beyond; // after end-diastole, the grid markers beyond the margin
  for (const MarkerPoint& m : all.markers) {
    const auto e = endo.find({m.slice, m.frame});
    if (m.kind != "grid" || m.frame == all.endDiastolicFrame || e == endo.end() ||
        contourDistance(e->second, {m.u, m.v}) >= SegmentationOptions{}.endocardialMarkerMargin)
      beyond.push_back(m);
  }
  const Counts a = score(all.markers, truth, radius), b = score(beyond, truth, radius);
  const int within = a.result - b.result, trueWithin = a.matched - b.matched;
  ASSERT_GE(within, 20); // 41 of 4283
  EXPECT_LT(trueWithin, 0.5 * within) << trueWithin << " of " << within << " true"; // 8
  const Counts d = score(segmentStudy(study).markers, truth, radius); // the default leaves them out
  EXPECT_GT(d.precision(), a.precision() + 0.004); // 0.979 -> 0.986
  EXPECT_GT(d.recall(), a.recall() - 0.01); // 0.971 -> 0.969
}
