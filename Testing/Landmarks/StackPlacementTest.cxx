// A short-axis stack without long-axis contours, placed along the LV by the model's radius
// profile: stacks cut from the generic model itself, scaled, turned and moved, whose base
// depth and length are known exactly.
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/landmarks/LandmarkPairing.h"
#include "tagmesh/landmarks/PlaneCut.h"
#include "tagmesh/landmarks/StackPlacement.h"
#include "tagmesh/segmentation/LVAxis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;
using namespace tagmesh;

namespace {

const fs::path kStackTestModel = fs::path(TAGMESH_SOURCE_DIR) / "ExampleData/lv_model.vtp";

struct Stack {
  std::vector<SliceContours> slices;
  double length = 0; ///< the image's base to apex, mm
};

// The model scaled by `scale`, its axis turned onto the usual apex direction and moved, cut
// by `count` planes `gap` mm apart, the first `depth` mm below the base.
Stack cutStack(const TriangleMesh& m, const LVFrame& mo, double scale, double depth, int count, double gap)
{
  const Eigen::Vector3d toBase = -anatomicalApexDirection();
  const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(mo.axis, toBase).toRotationMatrix();
  const Eigen::Vector3d shift(40, -20, 15);
  const Eigen::MatrixX3d V = ((scale * m.V * R.transpose()).rowwise() + shift.transpose());
  const Eigen::Vector3d base = scale * R * mo.base + shift;
  Stack out;
  out.length = scale * mo.length;
  for (int k = 0; k < count; ++k) {
    std::vector<CutPolyline> cuts = cutByPlane(V, m.F, base - (depth + k * gap) * toBase, toBase);
    std::sort(cuts.begin(), cuts.end(), [&](const CutPolyline& a, const CutPolyline& b) {
      return std::abs(enclosedArea(a.points, toBase)) > std::abs(enclosedArea(b.points, toBase));
    });
    SliceContours s;
    s.slice = "SA" + std::to_string(k + 1);
    s.normal = toBase;
    s.epi = cuts.at(0).points;
    if (cuts.size() >= 2)
      s.endo = cuts[1].points;
    s.planePoint = loopCentroid(s.epi);
    out.slices.push_back(s);
  }
  return out;
}

} // namespace

TEST(StackPlacement, RecoversTheBaseDepthAndLengthOfAModelCutStack)
{
  const TriangleMesh m = readTriangleMesh(kStackTestModel);
  const LVFrame mo = modelLVFrame(m.V, m.F);
  for (double scale : {0.8, 1.25})
    for (double depth : {3.0, 12.0})
      for (int count : {3, 6}) {
        SCOPED_TRACE("scale " + std::to_string(scale) + " depth " + std::to_string(depth) + " slices " +
                     std::to_string(count));
        const Stack st = cutStack(m, mo, scale, depth, count, 0.12 * mo.length * scale);
        const LVFrame im = imageLVFrame(st.slices);
        ASSERT_GT(im.axis.dot(-anatomicalApexDirection()), 0.99);
        const auto p = placeShortAxisStack(st.slices, im, m.V, m.F, mo, 0.0);
        ASSERT_TRUE(p.has_value());
        EXPECT_NEAR(p->baseDepth, depth, 0.02 * st.length);
        EXPECT_NEAR(p->length, st.length, 0.02 * st.length);
        EXPECT_LT(p->radiusRms, 0.01 * st.length);
        EXPECT_TRUE(p->epicardium);
      }
}

TEST(StackPlacement, TheBasalSliceOfAStackAloneIsPairedInsideTheModel)
{
  // Without the placement the basal slice (1 mm below the base) took the model's base rim,
  // whose cut has no cavity, and a stack of the basal half came out at 0.7 of its length.
  const TriangleMesh m = readTriangleMesh(kStackTestModel);
  const LVFrame mo = modelLVFrame(m.V, m.F);
  const Stack st = cutStack(m, mo, 1.1, 1.0, 4, 0.12 * mo.length * 1.1);
  const LandmarkSet set = pairLandmarks(st.slices, m.V, m.F);
  ASSERT_TRUE(set.stackPlacement.has_value());
  EXPECT_NEAR(set.imageFrame.length, st.length, 0.02 * st.length);
  for (const PlaneCorrespondence& pc : set.planes)
    EXPECT_GE(pc.relativePosition, LandmarkOptions{}.baseInset - 1e-6) << pc.slice;
  EXPECT_EQ(set.pairs.size(), 4u * 2 * LandmarkOptions{}.shortAxisPoints);
}

TEST(StackPlacement, TooFewSlicesGiveNoPlacement)
{
  const TriangleMesh m = readTriangleMesh(kStackTestModel);
  const LVFrame mo = modelLVFrame(m.V, m.F);
  const Stack st = cutStack(m, mo, 1.0, 5.0, 2, 10.0);
  EXPECT_FALSE(placeShortAxisStack(st.slices, imageLVFrame(st.slices), m.V, m.F, mo, 0.0).has_value());
}
