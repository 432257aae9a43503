// The grid markers are born at end-diastole, in the wall of that frame; a tagged slice's
// end-diastolic endocardium is then carried back from the next frame. Born in the wall first
// found, the crossings between it and the endocardium written were found in no frame (8 of the
// 10 end-diastolic crossings missed on the first study below lay in the wall written; recall
// over all frames 0.874), and crossings that the endocardium written leaves in the cavity were
// written at end-diastole. Born in the wall written, every
// end-diastolic marker lies in it, and every crossing of the truth well inside it is found.
#include "tagmesh/segmentation/Contour2D.h"
#include "tagmesh/segmentation/SegmentStudy.h"
#include "tagmesh/segmentation/SegmentationAgreement.h"
#include "tagmesh/segmentation/TagCrossings.h"
#include "tagmesh/test/TestSupport.h"

#include "SweepStudy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <utility>

using namespace tagmesh;

namespace {

struct Wall {
  Contour2D endo, epi;
};

// Each SA slice's wall at `frame`, in pixels.
std::map<std::string, Wall> walls(const std::vector<ContourPoint>& contours, int frame)
{
  std::map<std::string, Wall> out;
  for (const ContourPoint& p : contours)
    if (p.frame == frame && p.slice.rfind("SA", 0) == 0)
      (p.label == "endo" ? out[p.slice].endo : out[p.slice].epi).points.emplace_back(p.u, p.v);
  return out;
}

double depthInWall(const Wall& w, const Eigen::Vector2d& p)
{
  return insideMyocardium(w.endo, w.epi, p) ? std::min(contourDistance(w.endo, p), contourDistance(w.epi, p)) : -1;
}

} // namespace

TEST(EndDiastolicMarkers, AreBornInTheWallWrittenAndFindEveryCrossingWellInsideIt)
{
  // Sweep studies: tags of 7.2 px in a thin wall at SNR 20; 3.5 px at SNR 7.5.
  for (const test::SweepVariant& v : {test::SweepVariant{47645, 20.333, 4, 3, 15, 1.211, 247, 227, 8.762, 14.811},
                                      test::SweepVariant{2555, 7.521, 6, 2, 17, 1.648, 232, 232, 5.699, 7.98}}) {
    SCOPED_TRACE("seed " + std::to_string(v.seed));
    const std::filesystem::path dir = test::writeSweepStudy(v, "end-diastolic-markers");
    const Study study = loadStudy(dir);
    const StudySegmentation seg = segmentStudy(study);
    const int ed = seg.endDiastolicFrame;
    const auto wall = walls(seg.contours, ed);
    std::map<std::string, std::vector<Eigen::Vector2d>> found;
    int outside = 0;
    for (const MarkerPoint& m : seg.markers)
      if (m.kind == "grid" && m.frame == ed) {
        found[m.slice].emplace_back(m.u, m.v);
        const auto w = wall.find(m.slice);
        outside += w == wall.end() || depthInWall(w->second, {m.u, m.v}) < 0;
      }
    EXPECT_EQ(outside, 0) << "end-diastolic markers outside the wall written"; // 0 and 6 born in the first
    // The truth's crossings half a pixel or more inside the wall written, not found within 3 mm.
    const double radius = 3.0 / v.pixel;
    int inside = 0, missed = 0;
    for (const MarkerPoint& t : readMarkers(dir / "truth/markers.csv")) {
      const auto w = wall.find(t.slice);
      if (t.kind != "grid" || t.frame != ed || w == wall.end() || depthInWall(w->second, {t.u, t.v}) < 0.5)
        continue;
      ++inside;
      const auto& f = found[t.slice];
      missed += std::none_of(f.begin(), f.end(), [&](const Eigen::Vector2d& q) {
        return (q - Eigen::Vector2d(t.u, t.v)).norm() <= radius;
      });
    }
    ASSERT_GE(inside, 80);
    EXPECT_LE(missed, 1) << missed << " of " << inside; // 0 and 0 of 93 and 261 (4 and 0 born in the first)
    // Over all frames: the bounds at SNR 12 and over (0.90 / 0.95), and 9 (0.85 / 0.93).
    int reference = 0, result = 0, matched = 0;
    for (const MarkerAgreement& a : compareMarkers(seg.markers, readMarkers(dir / "truth/markers.csv"), radius)) {
      reference += a.reference;
      result += a.result;
      matched += a.matched;
    }
    // 0.942, 0.912 (0.874, 0.905 born in the first)
    EXPECT_GE(double(matched) / reference, v.snr >= 12 ? 0.90 : 0.85) << "recall";
    EXPECT_GE(double(matched) / result, v.snr >= 12 ? 0.95 : 0.93) << "precision"; // 0.964, 0.964 (0.961, 0.965)
  }
}
