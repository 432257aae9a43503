// Apical rings (ApicalRings.h) on an analytic ventricle: a half-ellipsoid cavity (apex at
// z = -c, base z = 0) with two long-axis planes x = x0 and y = y0 through its axis and
// one short-axis slice. Its cross-sections are ellipses centred on the axis.
#include "tagmesh/landmarks/ApicalRings.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tagmesh;

namespace {

const Eigen::Vector3d kCentre(3.0, -2.0, 0.0); // the axis, off the origin
const double kC = 60.0;                        // base to apex

// The U-shaped long-axis curve of the wall of semi-axes (a, b) in the plane through the axis
// along `dir` (x or y), from the base down through the apex and up again.
Eigen::MatrixX3d longAxisCurve(double a, double b, bool alongX, int n = 801)
{
  Eigen::MatrixX3d C(n, 3);
  for (int k = 0; k < n; ++k) {
    const double t = M_PI * k / (n - 1); // 0..pi: z = -c sin t, in-plane coordinate a cos t
    const double s = std::cos(t), z = -kC * std::sin(t);
    const Eigen::Vector3d p = alongX ? Eigen::Vector3d(a * s, 0, z) : Eigen::Vector3d(0, b * s, z);
    C.row(k) = (kCentre + p).transpose();
  }
  return C;
}

SliceContours longAxis(const char* name, double a, double b, bool alongX)
{
  SliceContours s;
  s.slice = name;
  s.role = SliceRole::LA;
  s.planePoint = kCentre;
  s.normal = alongX ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
  s.endo = longAxisCurve(a, b, alongX);
  s.epi = longAxisCurve(a + 8, b + 8, alongX);
  return s;
}

std::vector<SliceContours> study(double a, double b)
{
  SliceContours sa;
  sa.slice = "SA01";
  sa.role = SliceRole::SA;
  sa.planePoint = kCentre + Eigen::Vector3d(0, 0, -30);
  sa.normal = Eigen::Vector3d::UnitZ();
  sa.endo = sa.epi = Eigen::MatrixX3d::Zero(3, 3); // only its plane matters here
  return {sa, longAxis("LA01", a, b, true), longAxis("LA02", a, b, false)};
}

LVFrame frame()
{
  LVFrame f;
  f.base = kCentre;
  f.axis = Eigen::Vector3d::UnitZ();
  f.reference = Eigen::Vector3d::UnitX();
  f.length = kC;
  f.lengthKnown = true;
  return f;
}

// Radius of the ellipse (A, B) at polar angle th.
double ellipseRadius(double A, double B, double th)
{
  return A * B / std::hypot(B * std::cos(th), A * std::sin(th));
}

} // namespace

TEST(ApicalRings, CircularSectionsAreFoundExactly)
{
  const std::vector<SliceContours> rings = apicalRings(study(20, 20), frame());
  // Levels 35, 40, ..., 55 mm below the base (the SA slice is at 30, the apex at 60, margin 3).
  ASSERT_EQ(rings.size(), 5u);
  for (std::size_t i = 0; i < rings.size(); ++i) {
    const double depth = 30 + 5.0 * (i + 1), scale = std::sqrt(1 - depth * depth / (kC * kC));
    EXPECT_EQ(rings[i].slice, "ring" + std::to_string(i + 1));
    EXPECT_TRUE(rings[i].closed());
    EXPECT_NEAR(rings[i].planePoint.z(), -depth, 1e-12);
    ASSERT_EQ(rings[i].endo.rows(), 72);
    for (Eigen::Index k = 0; k < rings[i].endo.rows(); ++k) {
      EXPECT_NEAR(rings[i].endo(k, 2), -depth, 1e-12);
      // The polyline's chords put the crossings a few micrometres inside the curve.
      EXPECT_NEAR((rings[i].endo.row(k).head<2>() - kCentre.head<2>().transpose()).norm(), 20 * scale, 0.01);
      EXPECT_NEAR((rings[i].epi.row(k).head<2>() - kCentre.head<2>().transpose()).norm(), 28 * scale, 0.01);
    }
  }
}

TEST(ApicalRings, EllipticSectionsPassThroughTheCrossings)
{
  // Semi-axes 20 (x) and 14 (y): the ring meets the ellipse where the LA planes cut it, and
  // between them the curve a0 + a1 cos 2theta stays between the semi-axes, at most 4.8 %
  // outside the ellipse (at 45 degrees: 17 against 16.2 times the level's scale).
  const std::vector<SliceContours> rings = apicalRings(study(20, 14), frame());
  ASSERT_FALSE(rings.empty());
  const SliceContours& r = rings.front();
  const double scale = std::sqrt(1 - 35.0 * 35.0 / (kC * kC)), A = 20 * scale, B = 14 * scale;
  for (Eigen::Index k = 0; k < r.endo.rows(); ++k) {
    const Eigen::Vector2d v = r.endo.row(k).head<2>().transpose() - kCentre.head<2>();
    const double th = std::atan2(v.y(), v.x()), want = ellipseRadius(A, B, th);
    if (k % 18 == 0) // 0, 90, 180, 270 degrees: on the LA planes
      EXPECT_NEAR(v.norm(), want, 0.01) << k;
    EXPECT_GE(v.norm(), want - 0.01) << k;
    EXPECT_LE(v.norm(), 1.05 * want) << k;
    EXPECT_GE(v.norm(), B - 0.01);
    EXPECT_LE(v.norm(), A + 0.01);
  }
}

TEST(ApicalRings, NeedTwoLongAxisSlicesAndAShortAxisLevel)
{
  std::vector<SliceContours> s = study(20, 20);
  EXPECT_TRUE(apicalRings({s[0], s[1]}, frame()).empty()); // one LA slice
  EXPECT_TRUE(apicalRings({s[1], s[2]}, frame()).empty()); // no SA slice
  // A wall that one LA slice lacks has no ring; the other wall still has.
  s[2].endo.resize(0, 3);
  const std::vector<SliceContours> rings = apicalRings(s, frame());
  ASSERT_FALSE(rings.empty());
  EXPECT_EQ(rings[0].endo.rows(), 0);
  EXPECT_EQ(rings[0].epi.rows(), 72);
}
