// The LV axis the long-axis slices are searched along, and the mitral annulus they give, on
// cases whose answer is known.
#include "tagmesh/segmentation/LVAxis.h"
#include "tagmesh/segmentation/MitralAnnulus.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tagmesh;

TEST(LVAxis, ThroughCentresItPointsWhereTheCavityShrinks)
{
  const Eigen::Vector3d d = Eigen::Vector3d(0.3, -0.5, 0.8).normalized(), p0(10, -20, 5);
  for (double sign : {1.0, -1.0}) {
    std::vector<Eigen::Vector3d> centres;
    std::vector<double> areas;
    for (int k = 0; k < 4; ++k) {
      centres.push_back(p0 + sign * 10.0 * k * d);
      areas.push_back(1500.0 - 300.0 * k); // smaller towards +sign d
    }
    const auto axis = lvAxisFromShortAxis(centres, areas, Eigen::Vector3d::UnitZ());
    ASSERT_TRUE(axis);
    EXPECT_NEAR(axis->towardsApex.dot(sign * d), 1.0, 1e-9);
    EXPECT_LT((axis->point - (p0 + sign * 15.0 * d)).norm(), 1e-9); // the centres' mean
  }
}

TEST(LVAxis, OneSliceTakesItsNormalTowardsThePatientsLeftFrontAndFeet)
{
  // Normals of either sign, as scanners write them: the apex side is the same.
  const Eigen::Vector3d apexward = Eigen::Vector3d(0.58, -0.49, -0.65).normalized(), c(40, -5, 20);
  for (double sign : {1.0, -1.0}) {
    const auto axis = lvAxisFromShortAxis({c}, {900.0}, sign * 3.0 * apexward);
    ASSERT_TRUE(axis);
    EXPECT_NEAR(axis->towardsApex.dot(apexward), 1.0, 1e-12);
    EXPECT_EQ(axis->point, c);
  }
  EXPECT_FALSE(lvAxisFromShortAxis({}, {}, apexward));
}

TEST(LVAxis, TwoSlicesTakeTheirNormalAndAnatomyNotTheCavitiesForTheApexSide)
{
  // A basal slice cutting the narrowing at the annulus (cavity smaller than the next slice's),
  // the two shifted 3 mm apart by their breath-holds: the line through the centres would be
  // tilted 17 degrees and the cavities would point it to the base.
  const Eigen::Vector3d apexward = Eigen::Vector3d(0.6, -0.45, -0.65).normalized();
  const Eigen::Vector3d side = apexward.unitOrthogonal(), base(10, -5, 25);
  const std::vector<Eigen::Vector3d> centres = {base + 8 * apexward, base + 18 * apexward + 3 * side};
  for (double sign : {1.0, -1.0}) {
    const auto axis = lvAxisFromShortAxis(centres, {560.0, 600.0}, sign * apexward);
    ASSERT_TRUE(axis);
    EXPECT_NEAR(axis->towardsApex.dot(apexward), 1.0, 1e-12);
    EXPECT_LT((axis->point - 0.5 * (centres[0] + centres[1])).norm(), 1e-12);
  }
  // Three or more along the usual apex direction: anatomy again decides the side.
  const auto three = lvAxisFromShortAxis({base, base + 10 * apexward, base + 20 * apexward}, {500.0, 600.0, 400.0},
                                         Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(three);
  EXPECT_NEAR(three->towardsApex.dot(apexward), 1.0, 1e-9);
}

TEST(MitralAnnulus, FramesWhoseViewsDisagreeSayNothing)
{
  // Two views 4 mm apart agree (a saddle-shaped annulus cut in two places); at frames 2-4 the
  // second view's curves collapsed into the cavity, their ends 20 mm beyond the first's.
  SliceGeometry sa;
  sa.columns = sa.rows = 101;
  sa.origin = {-50, -50, 10}; // centre (0, 0, 10), normal +z
  std::vector<AnnulusFrame> annulus(7);
  for (std::size_t f = 0; f < annulus.size(); ++f) {
    annulus[f].towardsApex = -Eigen::Vector3d::UnitZ();
    const double second = (f >= 2 && f <= 4) ? 20 : 4;
    for (const auto& [view, depth] : {std::pair<std::size_t, double>{3, -2}, {5, -2 + second}})
      for (double y : {-20.0, 20.0}) {
        annulus[f].points.push_back({30, y, 10 - depth});
        annulus[f].views.push_back(view);
      }
  }
  const std::vector<double> d = annulusDepthBelowPlane(sa, annulus);
  EXPECT_NEAR(d[0], 0, 1e-9); // the views' mean
  EXPECT_NEAR(d[1], 0, 1e-9); // frames 0 and 1 (frame 2 says nothing)
  for (int f : {2, 3, 4})
    EXPECT_TRUE(std::isnan(d[f])) << f;
  EXPECT_NEAR(d[5], 0, 1e-9);
  // Trusted as one view, the collapsed frames would put the plane 6 mm above the base.
  for (auto& a : annulus)
    a.views.clear();
  EXPECT_NEAR(annulusDepthBelowPlane(sa, annulus)[3], 8, 1e-9);
}

TEST(MitralAnnulus, DepthBeyondThePlaneAlongTheApexSideOfItsNormalWithOneStrayFrameOutvoted)
{
  SliceGeometry sa;
  sa.columns = sa.rows = 101;
  sa.origin = {-50, -50, 10}; // centre (0, 0, 10), normal +z
  const Eigen::Vector3d apexward = -Eigen::Vector3d::UnitZ();
  // The annulus descends from 2 mm above the plane to 8 mm beyond it and back over 8 frames;
  // frame 3's view put one end 30 mm off (a stray cut), frame 6 has no long-axis view.
  const std::vector<double> truth = {-2, 0, 4, 8, 8, 4, 0, -2};
  std::vector<AnnulusFrame> annulus(truth.size());
  for (std::size_t f = 0; f < truth.size(); ++f) {
    annulus[f].towardsApex = apexward;
    for (double y : {-20.0, 20.0})
      annulus[f].points.push_back({30, y, 10 - truth[f]});
  }
  annulus[3].points[0].z() -= 60; // mean depth 8 + 30
  annulus[6].points.clear();
  for (const double sign : {1.0, -1.0}) { // either way the scanner wrote the normal
    SliceGeometry g = sa;
    g.columnDirection *= sign;
    if (sign < 0)
      g.origin = {-50, 50, 10};
    ASSERT_LT((g.center() - Eigen::Vector3d(0, 0, 10)).norm(), 1e-9);
    const std::vector<double> d = annulusDepthBelowPlane(g, annulus);
    ASSERT_EQ(d.size(), truth.size());
    EXPECT_NEAR(d[0], -2, 1e-9);  // median of -2 (7), -2 and 0
    EXPECT_NEAR(d[2], 4, 1e-9);   // median of 0, 4 and the stray 38
    EXPECT_NEAR(d[3], 8, 1e-9);   // the stray frame itself: median of 4, 38, 8
    EXPECT_NEAR(d[4], 8, 1e-9);
    EXPECT_NEAR(d[5], 6, 1e-9);   // frame 6 missing: the median of 8 and 4
    EXPECT_TRUE(std::isnan(d[6]));
    EXPECT_NEAR(d[7], -2, 1e-9);  // neighbours -2 (0) and frame 6 missing: median of -2, -2
  }
}
