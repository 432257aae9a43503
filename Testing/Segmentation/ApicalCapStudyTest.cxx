// A stack of nine short-axis slices 10 mm apart ends in the apical cap: the last slice lies
// past the apex of the cavity but not of the epicardium, a disk of myocardium with no pool.
// It gets its epicardium (no endocardium, as experts draw it) at most frames, close to the
// truth, and its markers; slices past the epicardium's apex get nothing.
#include "tagmesh/phantom/PhantomStudy.h"
#include "tagmesh/segmentation/SegmentStudy.h"
#include "tagmesh/segmentation/SegmentationAgreement.h"
#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

using namespace tagmesh;

namespace {

struct Segmented {
  std::filesystem::path dir; ///< the study, its truth in truth/
  StudySegmentation result;
};

Segmented segmentPhantom(const phantom::PhantomOptions& p, const std::string& name)
{
  const std::filesystem::path dir = test::tempDir(name);
  phantom::writePhantomStudy(p, dir);
  return {dir, segmentStudy(loadStudy(dir))};
}

std::set<std::string> slicesWithContours(const std::vector<ContourPoint>& contours)
{
  std::set<std::string> out;
  for (const ContourPoint& c : contours)
    out.insert(c.slice);
  return out;
}

} // namespace

TEST(ApicalCap, TheStacksLastSliceGetsItsDiskOfMyocardiumAndItsMarkers)
{
  for (std::uint64_t seed : {3, 8, 14, 27}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    phantom::PhantomOptions p;
    p.seed = seed;
    p.saSlices = 9;
    p.frames = 10;
    const Segmented s = segmentPhantom(p, "apical-cap-" + std::to_string(seed));
    const std::vector<ContourPoint> truth = readContours(s.dir / "truth/contours.csv");
    std::vector<double> dice;
    for (const ContourAgreement& a : compareContours(s.result.contours, truth))
      if (a.slice == "SA09" && a.inReference)
        dice.push_back(a.inResult ? a.dice : 0.0);
    ASSERT_EQ(dice.size(), 10u); // the truth has the cap at every frame
    int found = 0;
    for (double d : dice)
      found += d > 0;
    EXPECT_GE(found, 8) << "cap frames with contours";
    std::sort(dice.begin(), dice.end());
    EXPECT_GE(dice[dice.size() / 2], 0.9); // 0.946-0.968 on these seeds; by its edges alone 0.6-0.93
    for (const ContourPoint& c : s.result.contours)
      EXPECT_FALSE(c.slice == "SA09" && c.label == "endo") << "frame " << c.frame;
    int reference = 0, result = 0, matched = 0;
    for (const MarkerAgreement& m :
         compareMarkers(s.result.markers, readMarkers(s.dir / "truth/markers.csv"), 2.0))
      if (m.slice == "SA09") {
        reference += m.reference;
        result += m.result;
        matched += m.matched;
      }
    ASSERT_GT(reference, 0);
    EXPECT_GE(double(matched) / reference, 0.7);     // 0.75-1.0
    EXPECT_GE(double(matched) / std::max(1, result), 0.85); // 0.87-1.0
  }
}

TEST(ApicalCap, SlicesPastTheApexGetNoContours)
{
  phantom::PhantomOptions p; // 13 mm apart: SA08 and SA09 lie past the epicardium's apex
  p.saSlices = 9;
  p.sliceGap = 13;
  p.frames = 10;
  const Segmented s = segmentPhantom(p, "past-the-apex");
  const std::set<std::string> truth = slicesWithContours(readContours(s.dir / "truth/contours.csv"));
  ASSERT_FALSE(truth.count("SA08") || truth.count("SA09"));
  ASSERT_TRUE(truth.count("SA07"));
  const std::set<std::string> found = slicesWithContours(s.result.contours);
  EXPECT_FALSE(found.count("SA08"));
  EXPECT_FALSE(found.count("SA09"));
  EXPECT_TRUE(found.count("SA07"));
}

TEST(ApicalCap, FramesThatShowTheCavitysTipCountTowardsTheCap)
{
  // An untagged study whose last slice shows the cavity's tip at frames 2-11 of 18 and a cap at
  // the others: at 8 of 18 the cap fell short of three quarters of the frames, and those 8 were
  // left out (beyond the apex). The frames with the tip count now: every frame has contours.
  phantom::PhantomOptions p;
  p.seed = 4565;
  p.snr = 11.247;
  p.saSlices = 9;
  p.laSlices = 1;
  p.frames = 18;
  p.pixelSize = 1.343;
  p.matrix = 224;
  p.tags = false;
  const Segmented s = segmentPhantom(p, "apical-cap-tip");
  int scored = 0;
  for (const ContourAgreement& a : compareContours(s.result.contours, readContours(s.dir / "truth/contours.csv")))
    if (a.slice == "SA09" && a.inReference) {
      ++scored;
      ASSERT_TRUE(a.inResult) << "frame " << a.frame;
      EXPECT_GE(a.dice, 0.85) << "frame " << a.frame; // 0.872-0.976 (the caps 0.956-0.976)
    }
  EXPECT_EQ(scored, 18);
}
