// Landmark pairs that contradict a nearer one (ContradictingLandmarks.h): a ring of pairs
// whose image is the model scaled by 2, plus pairs placed next to some of them.
#include "tagmesh/landmarks/ContradictingLandmarks.h"
#include "tagmesh/segmentation/Error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tagmesh;

namespace {

LandmarkPair pair(long id, const Eigen::Vector3d& model, const Eigen::Vector3d& image)
{
  LandmarkPair p;
  p.id = id;
  p.model = model;
  p.image = image;
  return p;
}

/// 16 pairs on a circle of radius 20 (model), 40 (image): 7.8 mm apart on the model.
std::vector<LandmarkPair> ring()
{
  std::vector<LandmarkPair> v;
  for (int k = 0; k < 16; ++k) {
    const Eigen::Vector3d m(20 * std::cos(k * M_PI / 8), 20 * std::sin(k * M_PI / 8), 0);
    v.push_back(pair(k, m, 2 * m));
  }
  return v;
}

} // namespace

TEST(ContradictingLandmarks, ConsistentPairsAreKept)
{
  EXPECT_TRUE(contradictingLandmarks(ring(), 3.0).empty());
  // A close neighbour (2 mm, more than half the spacing) whose image agrees (4 mm at scale 2).
  auto v = ring();
  v.push_back(pair(100, v[3].model + Eigen::Vector3d(0, 0, 2), v[3].image + Eigen::Vector3d(0, 0, 4)));
  EXPECT_TRUE(contradictingLandmarks(v, 3.0).empty());
}

TEST(ContradictingLandmarks, TheLaterOfAContradictingPairIsLeftOut)
{
  auto v = ring();
  // 2 mm from pair 5 on the model, 12 mm from its image: stretched six-fold.
  v.push_back(pair(100, v[5].model + Eigen::Vector3d(0, 0, 2), v[5].image + Eigen::Vector3d(0, 0, 12)));
  // 1 mm from pair 9 (under half the spacing): left out even though its image agrees.
  v.push_back(pair(101, v[9].model + Eigen::Vector3d(0, 0, 1), v[9].image + Eigen::Vector3d(0, 0, 2)));
  const auto c = contradictingLandmarks(v, 3.0);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].kept, 5u);
  EXPECT_EQ(c[0].dropped, 16u);
  EXPECT_NEAR(c[0].modelDistance, 2.0, 1e-12);
  EXPECT_NEAR(c[0].imageDistance, 12.0, 1e-12);
  EXPECT_EQ(c[1].kept, 9u);
  EXPECT_EQ(c[1].dropped, 17u);
}

TEST(ContradictingLandmarks, RefusesANonPositiveSpacing)
{
  EXPECT_THROW(contradictingLandmarks(ring(), 0.0), Error);
  EXPECT_THROW(contradictingLandmarks(ring(), std::nan("")), Error);
}
