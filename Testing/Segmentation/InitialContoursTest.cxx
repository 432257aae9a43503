// Segmentation started from a user's contours: they are kept at the frame they are drawn on,
// steer the start (centre and search band), and the frames after them are scored against the
// phantom's truth; contours that do not fit the study are refused with the slice named.
#include "tagmesh/segmentation/Contour2D.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/SegmentStudy.h"
#include "tagmesh/segmentation/SegmentationAgreement.h"
#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;
using namespace tagmesh;

namespace {

// SA04 alone, its first four frames: a single-slice study as population studies acquire.
Study singleSlice(const Study& full)
{
  Study s = full;
  s.slices.clear();
  for (const StudyImage& sl : full.slices)
    if (sl.name == "SA04")
      s.slices.push_back(sl);
  s.slices.at(0).image.frames.resize(4);
  s.slices.at(0).image.triggerTimes.resize(4);
  return s;
}

// The truth's end-diastolic contours of `slice`, each point moved `grow` mm away from the
// endocardial centroid (a rough hand-drawn start).
std::vector<ContourPoint> roughContours(const std::vector<ContourPoint>& truth, const std::string& slice, double grow)
{
  std::vector<ContourPoint> out;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  int n = 0;
  for (const ContourPoint& p : truth)
    if (p.slice == slice && p.frame == 0 && p.label == "endo") {
      c += p.x;
      ++n;
    }
  c /= n;
  for (ContourPoint p : truth)
    if (p.slice == slice && p.frame == 0) {
      p.x += grow * (p.x - c).normalized();
      p.u = p.v = -1; // another tool's table: patient coordinates only
      out.push_back(p);
    }
  return out;
}

} // namespace

TEST(InitialContours, RoughContoursAreKeptAtTheirFrameAndTheNextFramesFindTheTruth)
{
  const Study study = singleSlice(loadStudy(test::kExampleStudy));
  const auto truth = readContours(test::kExampleStudy / "truth/contours.csv");
  SegmentationOptions o;
  o.markers = false;
  o.initialContours = roughContours(truth, "SA04", 2.0);
  const StudySegmentation seg = segmentStudy(study, o);

  // The start came from the given contours: the reported LV centre is their endo centroid.
  Contour2D given;
  const SliceGeometry& g = study.slices[0].image.geometry;
  for (const ContourPoint& p : o.initialContours)
    if (p.label == "endo")
      given.points.push_back(g.toPixel(p.x).head<2>());
  EXPECT_NEAR((seg.slices[0].centre - contourCentroid(given)).norm(), 0.0, 1e-9);

  // Frame 0 is the user's, point for point; frames 1-3 follow the image to the truth.
  std::size_t kept = 0;
  for (const ContourPoint& p : seg.contours)
    if (p.frame == 0) {
      ASSERT_LT(kept, o.initialContours.size());
      EXPECT_LE((p.x - o.initialContours[kept].x).norm(), 1e-4); // projected on the plane (4-decimal truth)
      ++kept;
    }
  EXPECT_EQ(kept, o.initialContours.size());
  int scored = 0;
  for (const ContourAgreement& a : compareContours(seg.contours, truth)) {
    if (a.slice != "SA04" || a.frame == 0 || a.frame > 3)
      continue;
    ++scored;
    ASSERT_TRUE(a.inResult) << "frame " << a.frame;
    EXPECT_GE(a.dice, 0.93) << "frame " << a.frame;
    EXPECT_LE(0.5 * (a.endoDistance + a.epiDistance), 1.0) << "frame " << a.frame;
  }
  EXPECT_EQ(scored, 3);
}

TEST(InitialContours, ContoursThatDoNotFitTheStudyAreRefused)
{
  const Study study = singleSlice(loadStudy(test::kExampleStudy));
  const auto truth = readContours(test::kExampleStudy / "truth/contours.csv");
  SegmentationOptions o;
  o.markers = false;
  auto expectRefusal = [&](std::vector<ContourPoint> c, const std::string& fragment) {
    o.initialContours = std::move(c);
    try {
      segmentStudy(study, o);
      ADD_FAILURE() << "accepted; expected: " << fragment;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  auto c = roughContours(truth, "SA04", 0.0);
  auto wrongSlice = c;
  for (auto& p : wrongSlice)
    p.slice = "SA09";
  expectRefusal(wrongSlice, "no short- or long-axis slice named 'SA09'");
  auto offPlane = c;
  offPlane[5].x += 20.0 * study.slices[0].image.geometry.normal();
  expectRefusal(offPlane, "outside the slice");
  auto badLabel = c;
  badLabel[0].label = "rv";
  expectRefusal(badLabel, "neither endo nor epi");
  auto endoOnly = c;
  endoOnly.erase(std::remove_if(endoOnly.begin(), endoOnly.end(), [](const ContourPoint& p) { return p.label == "epi"; }),
                 endoOnly.end());
  expectRefusal(endoOnly, "at least 3 points");
  auto shortEndo = c; // an endocardium of two points is neither a contour nor none (the apex)
  int kept = 0;
  shortEndo.erase(std::remove_if(shortEndo.begin(), shortEndo.end(),
                                 [&](const ContourPoint& p) { return p.label == "endo" && kept++ >= 2; }),
                  shortEndo.end());
  expectRefusal(shortEndo, "at least 3 or none");
}
