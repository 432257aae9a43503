// The distance from a point to a contour's edges: to the nearest edge's interior or its ends,
// the closing edge counted only for a closed contour.
#include "tagmesh/segmentation/Contour2D.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tagmesh;

TEST(ContourDistance, NearestEdgeOrCornerOfASquareOpenOrClosed)
{
  Contour2D square;
  square.points = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  EXPECT_NEAR(contourDistance(square, {2, 1}), 1.0, 1e-12);           // inside, to the bottom edge
  EXPECT_NEAR(contourDistance(square, {1.5, 2}), 1.5, 1e-12);         // inside, to the closing edge
  EXPECT_NEAR(contourDistance(square, {7, 8}), 5.0, 1e-12);           // outside, to the corner (4, 4)
  EXPECT_NEAR(contourDistance(square, {4, 2}), 0.0, 1e-12);           // on an edge
  square.closed = false;                                              // no edge from (0, 4) back to (0, 0)
  EXPECT_NEAR(contourDistance(square, {1.5, 2}), 2.0, 1e-12);         // to the top or bottom edge
  EXPECT_NEAR(contourDistance(square, {-3, 2}), std::hypot(3, 2), 1e-12); // to the end (0, 4) or the start
  EXPECT_TRUE(std::isinf(contourDistance(Contour2D{}, {0, 0})));
}
