// Plane cuts and the corresponding-sample rule on analytic shapes: a closed box-like tube
// (thick cup) built here, circles and arcs whose samples are known in closed form.
#include "tagmesh/landmarks/CorrespondingSamples.h"
#include "tagmesh/landmarks/LVFrame.h"
#include "tagmesh/landmarks/PlaneCut.h"
#include "tagmesh/segmentation/Error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tagmesh;

namespace {

// A closed thick cup: outer and inner cylinders (radii R, r, n-gons) from z = -depth to 0,
// the outer closed by a flat bottom at z = -depth, the inner by one at z = -depth + floor,
// joined by the flat annulus at z = 0. Outward oriented.
void thickCup(double R, double r, double depth, double floor, int n, int rings, Eigen::MatrixX3d& V,
              Eigen::MatrixX3i& F)
{
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> f;
  auto ring = [&](double rad, double z) {
    const int start = static_cast<int>(v.size());
    for (int k = 0; k < n; ++k)
      v.emplace_back(rad * std::cos(2 * M_PI * k / n), rad * std::sin(2 * M_PI * k / n), z);
    return start;
  };
  auto band = [&](int a, int b, bool flip) { // quads between rings a (lower) and b
    for (int k = 0; k < n; ++k) {
      const int k1 = (k + 1) % n;
      Eigen::Vector3i t1(a + k, a + k1, b + k1), t2(a + k, b + k1, b + k);
      if (flip) {
        std::swap(t1[1], t1[2]);
        std::swap(t2[1], t2[2]);
      }
      f.push_back(t1);
      f.push_back(t2);
    }
  };
  auto cap = [&](int a, double z, bool up) {
    const int c = static_cast<int>(v.size());
    v.emplace_back(0, 0, z);
    for (int k = 0; k < n; ++k) {
      Eigen::Vector3i t(c, a + (k + 1) % n, a + k);
      if (up)
        std::swap(t[1], t[2]);
      f.push_back(t);
    }
  };
  std::vector<int> outer, inner;
  for (int i = 0; i <= rings; ++i)
    outer.push_back(ring(R, -depth + depth * i / rings));
  for (int i = 0; i <= rings; ++i)
    inner.push_back(ring(r, -depth + floor + (depth - floor) * i / rings));
  for (int i = 0; i < rings; ++i) {
    band(outer[i], outer[i + 1], false); // outer wall faces outward
    band(inner[i], inner[i + 1], true);  // inner wall faces the cavity
  }
  band(inner.back(), outer.back(), true); // the base annulus at z = 0, facing +z
  cap(outer.front(), -depth, false);      // outer bottom faces -z
  cap(inner.front(), -depth + floor, true); // cavity floor faces +z (into the cavity)
  V.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (std::size_t i = 0; i < v.size(); ++i)
    V.row(static_cast<Eigen::Index>(i)) = v[i].transpose();
  F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t i = 0; i < f.size(); ++i)
    F.row(static_cast<Eigen::Index>(i)) = f[i].transpose();
}

} // namespace

TEST(PlaneCut, ThickCupCutAcrossGivesTwoEmbeddedLoops)
{
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;
  thickCup(30, 20, 80, 10, 48, 8, V, F);
  const auto cuts = cutByPlane(V, F, {0, 0, -35.3}, {0.05, 0.02, 1});
  ASSERT_EQ(cuts.size(), 2u);
  for (const CutPolyline& c : cuts) {
    EXPECT_TRUE(c.closed);
    ASSERT_EQ(c.triangles.size(), static_cast<std::size_t>(c.points.rows()));
    for (Eigen::Index i = 0; i < c.points.rows(); ++i) {
      const Eigen::Vector3d p = c.points.row(i).transpose();
      EXPECT_NEAR((p - Eigen::Vector3d(0, 0, -35.3)).dot(Eigen::Vector3d(0.05, 0.02, 1).normalized()), 0.0, 1e-9);
      // Start of segment i reproduced from its barycentric coordinates in its triangle.
      const int f = c.triangles[i];
      const Eigen::Vector3d b = c.segmentStart[i];
      const Eigen::Vector3d q = b[0] * V.row(F(f, 0)) + b[1] * V.row(F(f, 1)) + b[2] * V.row(F(f, 2));
      EXPECT_NEAR((q - p).norm(), 0.0, 1e-9);
      EXPECT_NEAR(b.sum(), 1.0, 1e-12);
    }
  }
  // Inner loop encloses about pi r^2 of the 48-gon (tilted plane: slightly more).
  const double a0 = enclosedArea(cuts[0].points, {0, 0, 1}), a1 = enclosedArea(cuts[1].points, {0, 0, 1});
  const double polygon = 0.5 * 48 * std::sin(2 * M_PI / 48);
  EXPECT_NEAR(std::min(a0, a1), polygon * 20 * 20, 1e-6 * 400);
  EXPECT_NEAR(std::max(a0, a1), polygon * 30 * 30, 1e-6 * 900);
  EXPECT_TRUE(cutByPlane(V, F, {0, 0, 10}, {0, 0, 1}).empty()); // above the cup
}

TEST(LVFrame, ModelFrameOfAThickCup)
{
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;
  thickCup(30, 20, 80, 10, 48, 8, V, F);
  // Rotate and shift it: the frame must follow.
  const Eigen::Matrix3d Rot = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 0.5).normalized()).toRotationMatrix();
  const Eigen::Vector3d shift(12, -40, 7);
  const Eigen::MatrixX3d W = (V * Rot.transpose()).rowwise() + shift.transpose();
  const LVFrame f = modelLVFrame(W, F);
  EXPECT_GT(f.axis.dot(Rot.col(2)), std::cos(0.5 * M_PI / 180)); // apex -> base = the cup's +z
  EXPECT_LT((f.base - shift).norm(), 0.1);                        // base centre at the rim plane
  EXPECT_NEAR(f.length, 80.0, 0.1);
  EXPECT_NEAR(f.reference.dot(f.axis), 0.0, 1e-12);
}

TEST(CorrespondingSamples, ClosedCircleStartsAtTheReferenceAndTurnsCounterClockwise)
{
  LVFrame f;
  f.axis = Eigen::Vector3d::UnitZ();
  f.reference = Eigen::Vector3d::UnitX();
  // A circle of radius 10 about (1, 2, 0), listed clockwise and starting at 200 degrees.
  const int n = 360;
  Eigen::MatrixX3d P(n, 3);
  for (int i = 0; i < n; ++i) {
    const double a = (200.0 - i) * M_PI / 180;
    P.row(i) << 1 + 10 * std::cos(a), 2 + 10 * std::sin(a), 0;
  }
  const auto q = closedContourSamples(P, f, {1, 2, 0}, 12);
  ASSERT_EQ(q.size(), 12u);
  for (int k = 0; k < 12; ++k) {
    const Eigen::Vector3d x = pointAt(P, q[k]);
    const double angle = std::atan2(x.y() - 2, x.x() - 1) * 180 / M_PI;
    EXPECT_NEAR(std::remainder(angle - 30.0 * k, 360.0), 0.0, 0.01) << k;
  }
  EXPECT_THROW(closedContourSamples(P, f, {40, 2, 0}, 12), Error); // centre outside
}

TEST(CorrespondingSamples, OpenArcRunsFromTheReferenceSideAndFindsTheApex)
{
  LVFrame f;
  f.axis = Eigen::Vector3d::UnitZ();
  f.reference = Eigen::Vector3d::UnitX();
  f.base = Eigen::Vector3d::Zero();
  // A U-shaped curve in the plane y = 0 from (-20, 0, 0) down to (0, 0, -50) and up to (20, 0, 0).
  const int n = 201;
  Eigen::MatrixX3d P(n, 3);
  for (int i = 0; i < n; ++i) {
    const double t = M_PI * i / (n - 1);
    P.row(i) << -20 * std::cos(t), 0, -50 * std::sin(t);
  }
  const auto q = openContourSamples(P, f, Eigen::Vector3d::UnitY(), 5);
  EXPECT_NEAR(pointAt(P, q.front()).x(), 20.0, 1e-9); // starts at the +x (reference) end
  EXPECT_NEAR(pointAt(P, q.back()).x(), -20.0, 1e-9);
  EXPECT_NEAR(pointAt(P, q[2]).z(), -50.0, 1e-2);     // middle sample at the tip (symmetric arc)
  const auto tip = apexOfOpenContour(P, f);
  ASSERT_TRUE(tip.has_value());
  EXPECT_NEAR(pointAt(P, *tip).z(), -50.0, 1e-9);
  // A curve that does not turn round the apex has none.
  EXPECT_FALSE(apexOfOpenContour(P.topRows(60), f).has_value());
}
