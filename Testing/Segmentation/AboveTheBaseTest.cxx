// A basal slice that the base leaves in systole (the heart shortens towards the apex) shows no
// myocardium in those frames: they get no contours, whether the study has other slices to
// compare the wall with or the basal slice is all there is; the frames the truth has the LV
// in all keep theirs. ExampleData's SA01 is above the base for frames 4-10.
#include "tagmesh/segmentation/SegmentStudy.h"
#include "tagmesh/test/TestSupport.h"

#include "SweepStudy.h"

#include <gtest/gtest.h>

#include <set>

using namespace tagmesh;

namespace {

std::set<int> framesWithContours(const std::vector<ContourPoint>& contours, const std::string& slice)
{
  std::set<int> out;
  for (const ContourPoint& p : contours)
    if (p.slice == slice)
      out.insert(p.frame);
  return out;
}

Study onlySlices(const Study& full, const std::set<std::string>& names)
{
  Study s = full;
  s.slices.clear();
  for (const StudyImage& sl : full.slices)
    if (names.count(sl.name))
      s.slices.push_back(sl);
  return s;
}

// SA01's frames past the base that keep contours, after checking that none the truth has is lost.
int framesKeptPastTheBase(const Study& study, const std::set<int>& truth, SegmentationOptions o = {})
{
  o.markers = false;
  const std::set<int> found = framesWithContours(segmentStudy(study, o).contours, "SA01");
  for (int f : truth)
    EXPECT_TRUE(found.count(f)) << "SA01 frame " << f << " shows the LV but was left out";
  int kept = 0;
  for (int f : found)
    kept += !truth.count(f);
  return kept;
}

} // namespace

TEST(AboveTheBase, FramesPastTheBaseAreLeftOutWithOrWithoutOtherSlicesToCompare)
{
  const Study full = loadStudy(test::kExampleStudy);
  const std::set<int> truth = framesWithContours(readContours(test::kExampleStudy / "truth/contours.csv"), "SA01");
  ASSERT_EQ(truth.size(), 13u); // frames 0-3 and 11-19
  // Against the other slices' wall (its change since end-diastole): none (the wall/blood ratio
  // alone kept frames 4 and 10; with the wall change, frame 4 until the half level in time).
  EXPECT_EQ(framesKeptPastTheBase(onlySlices(full, {"SA01", "SA02", "SA03", "SA04"}), truth), 0);
  // Alone, against the trend its own wall's level follows as the tags fade: one frame at the
  // base's crossing keeps contours (against its brightest wall since end-diastole, four did:
  // on the way back the fading had brightened the wall above that).
  EXPECT_LE(framesKeptPastTheBase(onlySlices(full, {"SA01"}), truth), 1);
}

// The frame either side of the run left out above the base, where the base has just passed the
// slab's middle: its wall lies a little under the wall change rule's 0.8 of the others' change
// or a little over it (0.80-0.86 on two sweeps: what lies above the base differs). Half way
// from 1 to the run's darkest parts them. Two sweep studies (SNR 26 with long-axis views, 7.5
// without): without the half level they kept two such frames and one; with it, none, and
// every frame the truth has the LV in keeps its contours.
TEST(AboveTheBase, TheFramesHalfPastTheBaseBesideTheRunLeftOutAreLeftOutToo)
{
  for (const test::SweepVariant& v : {test::SweepVariant{20372, 25.8, 3, 3, 25, 1.811, 244, 218, 7.658, 22.37},
                                      test::SweepVariant{90748, 7.5, 4, 0, 21, 1.616, 221, 184, 7.97, 6.392}}) {
    SCOPED_TRACE("seed " + std::to_string(v.seed));
    const std::filesystem::path dir = test::writeSweepStudy(v, "half-past-the-base");
    const Study study = loadStudy(dir);
    const std::set<int> truth = framesWithContours(readContours(dir / "truth/contours.csv"), "SA01");
    ASSERT_LT(truth.size(), static_cast<std::size_t>(v.frames)); // the base leaves SA01 in systole
    SegmentationOptions without;
    without.halfPastBaseDarkest = 0;
    EXPECT_GE(framesKeptPastTheBase(study, truth, without), 1); // 2 and 1
    EXPECT_EQ(framesKeptPastTheBase(study, truth), 0);
  }
}
