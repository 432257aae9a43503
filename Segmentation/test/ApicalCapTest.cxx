// Apical caps on disks whose edges are known exactly (each pixel the mean of its area), and
// the stack's narrowing on a paraboloid.
#include "tagmesh/segmentation/ApicalCap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace tagmesh;

namespace {

// A disk of `level` and `radius` px about `c` on `outside`, seeded Gaussian noise of `sigma`.
FloatImage disk(const Eigen::Vector2d& c, double radius, double level, double outside, double sigma = 5)
{
  FloatImage img(96, 96);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, sigma);
  constexpr int kSub = 8;
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.columns; ++u) {
      double sum = 0;
      for (int b = 0; b < kSub; ++b)
        for (int a = 0; a < kSub; ++a) {
          const double x = u + (a + 0.5) / kSub - 0.5, y = v + (b + 0.5) / kSub - 0.5;
          sum += std::hypot(x - c.x(), y - c.y()) < radius ? level : outside;
        }
      img.at(u, v) = static_cast<float>(sum / (kSub * kSub) + noise(rng));
    }
  return img;
}

double radiusAbout(const Contour2D& c, const Eigen::Vector2d& about)
{
  double r = 0;
  for (const Eigen::Vector2d& p : c.points)
    r += (p - about).norm();
  return r / c.points.size();
}

const Eigen::Vector2d kDiskCentre(48.3, 47.6);

} // namespace

TEST(ApicalCap, TheStacksNarrowingFollowsAParaboloidsTip)
{
  // r^2 = 10 (40 - z): r = 20 at z = 0, sqrt(300) at 10, sqrt(200) at 20, sqrt(50) at 35.
  const double r2 = std::sqrt(300.0);
  EXPECT_NEAR(capRadiusMm(20, r2, 10, 10), std::sqrt(200.0), 1e-9);
  EXPECT_EQ(capRadiusMm(20, r2, 10, 25), 0.0); // under 0.45 r2: past the apex
  EXPECT_NEAR(capRadiusMm(15, r2, 10, 10), 0.75 * r2, 1e-9); // widening: no narrowing to follow
  EXPECT_NEAR(capRadiusMm(0, r2, 0, 10), 0.75 * r2, 1e-9);   // no slice before
}

TEST(ApicalCap, AClearEdgeOutweighsAPriorAFewPerCentOff)
{
  const FloatImage img = disk(kDiskCentre, 9.0, 120, 40);
  for (double expected : {8.6, 9.4}) {
    CapNeighbour n{12.0, 120.0, expected};
    ApicalCapMeasures m;
    const auto cap = apicalCap(img, kDiskCentre, 1.0, n, {}, {}, &m);
    ASSERT_TRUE(cap) << "expected " << expected;
    EXPECT_TRUE(cap->endo.empty());
    EXPECT_NEAR(radiusAbout(cap->epi, kDiskCentre), 9.0, 0.25) << "expected " << expected; // 8.77, 9.00
    EXPECT_NEAR(m.levelRatio, 1.0, 0.05);
    EXPECT_GT(m.edgeFraction, 0.9);
  }
}

TEST(ApicalCap, NoDiskNoCap)
{
  const CapNeighbour n{12.0, 120.0, 9.0};
  ApicalCapMeasures m;
  // Tissue all round (liver past the apex): no edge.
  EXPECT_FALSE(apicalCap(disk(kDiskCentre, 9.0, 120, 120), kDiskCentre, 1.0, n, {}, {}, &m));
  EXPECT_LT(m.edgeFraction, 0.5);
  // Lung: darker than the neighbour's wall.
  EXPECT_FALSE(apicalCap(disk(kDiskCentre, 9.0, 40, 20), kDiskCentre, 1.0, n, {}, {}, &m));
  EXPECT_LT(m.levelRatio, 0.7);
  // Wider than the neighbour's epicardium: no cap of it.
  EXPECT_FALSE(apicalCap(disk(kDiskCentre, 14.0, 120, 40), kDiskCentre, 1.0, {12.0, 120.0, 13.0}, {}, {}, &m));
  EXPECT_GT(m.radiusRatio, 1.05);
  // The stack's narrowing ended before the slice.
  EXPECT_FALSE(apicalCap(disk(kDiskCentre, 9.0, 120, 40), kDiskCentre, 1.0, {12.0, 120.0, 0.0}, {}));
}
