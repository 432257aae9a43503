// A contour carried back by the affine map of markers whose motion is known: a frame's
// endocardium returns to where it was, through noise in the markers, and a map that the
// markers cannot give (too few, on one line, folding) is none.
#include "tagmesh/segmentation/CarriedContour.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace tagmesh;

namespace {

// A wall's markers on a ring of radius 14-20 px about (60, 50), and an endocardium of radius
// 12 px, both moved by a contraction (0.94 radially, 0.97 along), a 6 degree twist and a
// 1.5 px shift: about a frame of early systole on a 1.5 mm pixel.
const Eigen::Matrix2d kLinear = Eigen::Rotation2Dd(6 * M_PI / 180).toRotationMatrix() *
                                Eigen::Vector2d(0.94, 0.97).asDiagonal();
const Eigen::Vector2d kCentre(60, 50), kShift(1.5, -0.8);

Eigen::Vector2d wallMotion(const Eigen::Vector2d& p) { return kCentre + kLinear * (p - kCentre) + kShift; }

Contour2D ringOfRadius(double radius)
{
  Contour2D c;
  for (int k = 0; k < 72; ++k)
    c.points.push_back(kCentre + radius * Eigen::Vector2d(std::cos(k * M_PI / 36), std::sin(k * M_PI / 36)));
  return c;
}

} // namespace

TEST(CarriedContour, TheNextFramesEndocardiumReturnsToItsPlaceThroughTheMarkersMotion)
{
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.2); // px, the markers' placement
  std::vector<Eigen::Vector2d> from, to;
  for (int k = 0; k < 24; ++k) {
    const double r = 14 + 6 * (k % 3) / 2.0, t = k * 2 * M_PI / 24;
    const Eigen::Vector2d p = kCentre + r * Eigen::Vector2d(std::cos(t), std::sin(t));
    from.push_back(p);
    to.push_back(wallMotion(p) + Eigen::Vector2d(noise(rng), noise(rng)));
  }
  const auto map = pairedAffineMap(from, to);
  ASSERT_TRUE(map.has_value());
  Contour2D next = ringOfRadius(12);
  for (auto& p : next.points)
    p = wallMotion(p);
  const Contour2D back = mappedBack(next, *map);
  double worst = 0;
  for (std::size_t k = 0; k < back.points.size(); ++k)
    worst = std::max(worst, (back.points[k] - ringOfRadius(12).points[k]).norm());
  EXPECT_LT(worst, 0.15); // 24 markers of 0.2 px noise; the wall moved up to 2.4 px
}

TEST(CarriedContour, TooFewCollinearOrFoldingMarkersGiveNoMap)
{
  std::vector<Eigen::Vector2d> from, to;
  for (int k = 0; k < 5; ++k) {
    from.emplace_back(10 + 3 * k, 20 + 2 * (k % 2));
    to.push_back(wallMotion(from.back()));
  }
  EXPECT_FALSE(pairedAffineMap(from, to).has_value()); // five pairs, six needed
  std::vector<Eigen::Vector2d> line, lineTo;
  for (int k = 0; k < 10; ++k) {
    line.emplace_back(10 + k, 20 + 2 * k);
    lineTo.push_back(wallMotion(line.back()));
  }
  EXPECT_FALSE(pairedAffineMap(line, lineTo).has_value()); // all on one line
  std::vector<Eigen::Vector2d> ring, mirrored;
  for (int k = 0; k < 12; ++k) {
    ring.push_back(kCentre + 15 * Eigen::Vector2d(std::cos(k * M_PI / 6), std::sin(k * M_PI / 6)));
    mirrored.emplace_back(2 * kCentre.x() - ring.back().x(), ring.back().y());
  }
  EXPECT_FALSE(pairedAffineMap(ring, mirrored).has_value()); // a mirror image, no motion of a wall
  EXPECT_FALSE(pairedAffineMap(ring, std::vector<Eigen::Vector2d>(11, kCentre)).has_value()); // unpaired
}
