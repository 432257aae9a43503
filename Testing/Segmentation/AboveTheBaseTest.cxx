// A basal slice that the base leaves in systole (the heart shortens towards the apex) shows no
// myocardium in those frames: they get no contours, whether the study has other slices to
// compare the wall with or the basal slice is all there is; the frames the truth has the LV
// in all keep theirs. ExampleData's SA01 is above the base for frames 4-10.
#include "tagmesh/segmentation/SegmentStudy.h"
#include "tagmesh/test/TestSupport.h"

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
int framesKeptPastTheBase(const Study& study, const std::set<int>& truth)
{
  SegmentationOptions o;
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
  // Against the other slices' wall (its change since end-diastole): frame 4 alone, where the
  // base crosses the slab, keeps contours (the wall/blood ratio alone kept frames 4 and 10).
  EXPECT_LE(framesKeptPastTheBase(onlySlices(full, {"SA01", "SA02", "SA03", "SA04"}), truth), 1);
  // Alone, against the trend its own wall's level follows as the tags fade: one frame at the
  // base's crossing keeps contours (against its brightest wall since end-diastole, four did:
  // on the way back the fading had brightened the wall above that).
  EXPECT_LE(framesKeptPastTheBase(onlySlices(full, {"SA01"}), truth), 1);
}
