// `segmentStudy` on ExampleData's phantom study against its exact truth: contours (Dice and
// distance), markers at end-diastole (recall, precision, localisation) and markers tracked
// through the cycle (kept with the right identity, error at end-systole). The bounds are the
// acceptance figures of the segmentation stage.
#include "tagmesh/segmentation/SegmentStudy.h"
#include "tagmesh/segmentation/SegmentationAgreement.h"
#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;
using namespace tagmesh;

namespace {

double medianOrFar(std::vector<double> v)
{
  if (v.empty())
    return 1e9;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

const MarkerPoint* find(const std::vector<MarkerPoint>& m, const std::string& slice, int frame, long id)
{
  for (const auto& x : m)
    if (x.slice == slice && x.frame == frame && x.id == id)
      return &x;
  return nullptr;
}

double pixelDistance(const MarkerPoint& a, const MarkerPoint& b) { return std::hypot(a.u - b.u, a.v - b.v); }

} // namespace

TEST(SegmentationAccuracy, PhantomStudyMeetsTheAcceptanceBounds)
{
  const Study study = loadStudy(test::kExampleStudy);
  const StudySegmentation seg = segmentStudy(study);
  ASSERT_EQ(seg.endDiastolicFrame, 0);
  ASSERT_EQ(seg.endSystolicFrame, 7); // 280 ms of 800 ms, the phantom's end-systole
  const auto truthContours = readContours(test::kExampleStudy / "truth/contours.csv");
  const auto truthMarkers = readMarkers(test::kExampleStudy / "truth/markers.csv");

  // Contours: every SA slice the truth has at ED and ES.
  int scored = 0, scoredLA = 0;
  double minDice = 1, maxSa = 0, maxLa = 0; // printed for docs/segmentation.md
  for (const ContourAgreement& a : compareContours(seg.contours, truthContours)) {
    if (a.slice.rfind("LA", 0) == 0 && (a.frame == 0 || a.frame == 7)) {
      ++scoredLA;
      maxLa = std::max({maxLa, a.endoDistance, a.epiDistance});
      ASSERT_TRUE(a.inResult && a.inReference) << a.slice << " frame " << a.frame;
      EXPECT_LE(a.endoDistance, 1.5) << a.slice << " frame " << a.frame;
      EXPECT_LE(a.epiDistance, 1.5) << a.slice << " frame " << a.frame;
    }
    if (a.slice.rfind("SA", 0) != 0 || (a.frame != 0 && a.frame != 7) || !a.inReference)
      continue;
    ++scored;
    ASSERT_TRUE(a.inResult) << a.slice << " frame " << a.frame << " has no contours";
    EXPECT_GE(a.dice, 0.90) << a.slice << " frame " << a.frame;
    EXPECT_LE(0.5 * (a.endoDistance + a.epiDistance), 1.0) << a.slice << " frame " << a.frame;
    minDice = std::min(minDice, a.dice);
    maxSa = std::max(maxSa, 0.5 * (a.endoDistance + a.epiDistance));
  }
  EXPECT_EQ(scored, 13); // 7 SA slices at ED, 6 at ES (the basal one is above the base then)
  EXPECT_EQ(scoredLA, 4);

  // Markers at end-diastole.
  const double radius = 1.5; // pixels; tag lines are 5 pixels apart
  int ref = 0, res = 0, matched = 0;
  std::vector<double> errors;
  for (const auto& a : compareMarkers(seg.markers, truthMarkers, radius))
    if (a.frame == 0) {
      ref += a.reference;
      res += a.result;
      matched += a.matched;
      errors.insert(errors.end(), a.errors.begin(), a.errors.end());
    }
  ASSERT_GT(ref, 200);
  EXPECT_GE(static_cast<double>(matched) / ref, 0.90) << "recall";
  EXPECT_GE(static_cast<double>(matched) / res, 0.95) << "precision";
  EXPECT_LE(medianOrFar(errors), 0.3) << "median localisation error at ED, pixels";

  // Tracking: each ED marker paired with its true marker keeps that identity; wherever the
  // truth still has the marker, ours must be there and within the pairing radius.
  std::map<std::pair<std::string, long>, long> truthIdOf; // (slice, our id) -> true id
  for (const auto& m : seg.markers) {
    if (m.frame != 0 || m.kind != "grid")
      continue;
    const MarkerPoint* best = nullptr;
    for (const auto& t : truthMarkers)
      if (t.frame == 0 && t.slice == m.slice && pixelDistance(m, t) <= radius &&
          (!best || pixelDistance(m, t) < pixelDistance(m, *best)))
        best = &t;
    if (best)
      truthIdOf[{m.slice, m.id}] = best->id;
  }
  int expected = 0, kept = 0;
  std::vector<double> esErrors;
  for (const auto& [key, tid] : truthIdOf)
    for (int f = 1; f < study.frameCount(); ++f) {
      const MarkerPoint* t = find(truthMarkers, key.first, f, tid);
      if (!t)
        continue;
      ++expected;
      const MarkerPoint* m = find(seg.markers, key.first, f, key.second);
      if (m && pixelDistance(*m, *t) <= radius) {
        ++kept;
        if (f == 7)
          esErrors.push_back(pixelDistance(*m, *t));
      }
    }
  ASSERT_GT(expected, 1000);
  EXPECT_GE(static_cast<double>(kept) / expected, 0.85) << "markers kept through the cycle";
  EXPECT_LE(medianOrFar(esErrors), 0.5) << "median error at ES, pixels";
  std::printf("contours: %d slice frames scored, Dice >= %.3f, SA distance <= %.3f px, LA <= %.3f px; "
              "ED markers: recall %.3f precision %.3f median %.3f px; tracked: kept %.3f, ES median %.3f px\n",
              scored, minDice, maxSa, maxLa, double(matched) / ref, double(matched) / res, medianOrFar(errors),
              double(kept) / expected, medianOrFar(esErrors));
}
