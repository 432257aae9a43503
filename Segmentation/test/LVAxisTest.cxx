// The LV axis the long-axis slices are searched along, on cases whose answer is known.
#include "tagmesh/segmentation/LVAxis.h"

#include <gtest/gtest.h>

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
