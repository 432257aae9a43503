// Arc-length sampling and polygon predicates against analytic curves.
#include "tagmesh/landmarks/ContourSampling.h"
#include "tagmesh/landmarks/PlanarPolygon.h"
#include "tagmesh/segmentation/Error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tagmesh;

TEST(ContourSampling, ClosedCircleIsSampledEvenly)
{
  // A circle of radius 20 given by 1000 uneven points; 36 samples must be 10 degrees apart.
  Eigen::MatrixXd P(1000, 3);
  for (int k = 0; k < 1000; ++k) {
    const double t = 2 * M_PI * std::pow(k / 1000.0, 1.3);
    P.row(k) << 20 * std::cos(t), 20 * std::sin(t), 5;
  }
  const Eigen::MatrixXd S = resampleByArcLength(P, 36, true);
  ASSERT_EQ(S.rows(), 36);
  EXPECT_LT((S.row(0) - P.row(0)).norm(), 1e-12);
  const double chord = 2 * 20 * std::sin(M_PI / 36);
  for (int k = 0; k < 36; ++k)
    EXPECT_NEAR((S.row((k + 1) % 36) - S.row(k)).norm(), chord, 0.01);
  EXPECT_NEAR(polylineLength(P, true), 2 * M_PI * 20, 0.05);
}

TEST(ContourSampling, OpenCurveKeepsBothEnds)
{
  Eigen::MatrixXd P(3, 2);
  P << 0, 0, 3, 0, 3, 4;
  const Eigen::MatrixXd S = resampleByArcLength(P, 8, false);
  EXPECT_LT((S.row(0) - P.row(0)).norm(), 1e-12);
  EXPECT_LT((S.row(7) - P.row(2)).norm(), 1e-12);
  EXPECT_NEAR((S.row(1) - S.row(0)).norm(), 1.0, 1e-12);
  EXPECT_EQ(sampleCountForSpacing(P, 1.0, false), 8);
}

TEST(ContourSampling, RejectsDegenerateInput)
{
  Eigen::MatrixXd one(1, 3);
  one << 1, 2, 3;
  EXPECT_THROW(resampleByArcLength(one, 5, true), Error);
  Eigen::MatrixXd same(3, 3);
  same.setOnes();
  EXPECT_THROW(resampleByArcLength(same, 5, true), Error);
  Eigen::MatrixXd nanPts(2, 3);
  nanPts << 0, 0, 0, NAN, 0, 0;
  EXPECT_THROW(resampleByArcLength(nanPts, 5, false), Error);
}

TEST(PlanarPolygon, AreaAndInside)
{
  Eigen::MatrixX2d sq(4, 2);
  sq << 0, 0, 2, 0, 2, 2, 0, 2;
  EXPECT_DOUBLE_EQ(polygonArea(sq), 4.0);
  EXPECT_TRUE(pointInPolygon(sq, {1, 1}));
  EXPECT_FALSE(pointInPolygon(sq, {3, 1}));
  EXPECT_FALSE(pointInPolygon(sq, {1, -0.1}));
}
