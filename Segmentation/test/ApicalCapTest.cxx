// The apical cap (a slice past the cavity's apex: a disc of wall, drawn with its epicardium
// alone) on analytic images whose answer is known.
#include "tagmesh/segmentation/ApicalCap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace tagmesh;

namespace {

// 100 x 100 pixels: `centreLevel` within `inner` px of (52, 47), `wall` out to `outer` px,
// `beyond` further out, with Gaussian noise of 8.
FloatImage disc(double inner, double outer, float centreLevel, float wall, float beyond, unsigned seed = 3)
{
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.f, 8.f);
  FloatImage img(100, 100);
  for (int v = 0; v < 100; ++v)
    for (int u = 0; u < 100; ++u) {
      const double r = std::hypot(u - 52.0, v - 47.0);
      img.at(u, v) = (r < inner ? centreLevel : (r < outer ? wall : beyond)) + noise(rng);
    }
  return img;
}

// The slice before the cap: a cavity of 7 px and a wall out to 13 px, blood 400, wall 120.
ShortAxisBoundary neighbour()
{
  ShortAxisBoundary b;
  for (int k = 0; k < 96; ++k) {
    const Eigen::Vector2d d(std::cos(2 * M_PI * k / 96), std::sin(2 * M_PI * k / 96));
    b.endo.points.push_back(Eigen::Vector2d(50, 50) + 7 * d);
    b.epi.points.push_back(Eigen::Vector2d(50, 50) + 13 * d);
  }
  b.bloodLevel = 400;
  b.wallLevel = 120;
  b.threshold = 260;
  return b;
}

double meanRadius(const Contour2D& c, const Eigen::Vector2d& centre)
{
  double sum = 0;
  for (const Eigen::Vector2d& p : c.points)
    sum += (p - centre).norm();
  return sum / c.points.size();
}

} // namespace

TEST(ApicalCap, TheDiscOfWallPastTheCavityIsFoundWithItsEpicardiumAlone)
{
  // The axis point 3 px off the disc's centre (the axis is fitted through a few centroids),
  // and an expected radius 2 px off the true 9 px, on either side.
  for (double expected : {7.0, 11.0})
    for (unsigned seed : {1u, 2u, 3u}) {
      const FloatImage img = disc(0, 9, 0, 120, 60, seed);
      const auto cap = apicalCapBoundary(img, {54, 49}, 1.0, neighbour(), expected);
      ASSERT_TRUE(cap) << "expected " << expected << " seed " << seed;
      EXPECT_TRUE(cap->endo.empty());
      EXPECT_NEAR(meanRadius(cap->epi, {52, 47}), 9.0, 0.6) << "expected " << expected << " seed " << seed;
      for (const Eigen::Vector2d& p : cap->epi.points)
        EXPECT_NEAR((p - Eigen::Vector2d(52, 47)).norm(), 9.0, 2.0);
    }
}

TEST(ApicalCap, NoCapWhereThereIsAPoolNoDiscOrOneLargerThanTheSliceBefore)
{
  // A small cavity of blood: the normal segmentation's, not a cap.
  EXPECT_FALSE(apicalCapBoundary(disc(4, 9, 400, 120, 60), {52, 47}, 1.0, neighbour(), 9.0));
  // Tissue at the wall's level all round (past the heart's tip): no edge.
  EXPECT_FALSE(apicalCapBoundary(disc(0, 9, 0, 120, 120), {52, 47}, 1.0, neighbour(), 9.0));
  // A disc wider than the slice before it (another structure).
  EXPECT_FALSE(apicalCapBoundary(disc(0, 20, 0, 120, 60), {52, 47}, 1.0, neighbour(), 18.0));
  // Tissue far darker than the wall.
  EXPECT_FALSE(apicalCapBoundary(disc(0, 9, 0, 50, 10), {52, 47}, 1.0, neighbour(), 9.0));
}

TEST(ApicalCap, TheExpectedRadiusIsExtrapolatedAlongTheStackWithinBounds)
{
  EXPECT_NEAR(expectedCapRadius(20, 16, 10, 10), 12.0, 1e-12); // 4 mm less per slice
  EXPECT_NEAR(expectedCapRadius(20, 16, 10, 40), 0.35 * 16, 1e-12);
  EXPECT_NEAR(expectedCapRadius(14, 16, 10, 10), 0.9 * 16, 1e-12); // not wider than the slice before
  EXPECT_NEAR(expectedCapRadius(0, 16, 0, 10), 0.6 * 16, 1e-12);
}
