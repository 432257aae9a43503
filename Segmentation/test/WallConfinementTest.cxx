// The tag modulation confined to the wall, on an analytic image and contours whose answer is
// known.
#include "tagmesh/segmentation/GaborFilterBank.h"
#include "tagmesh/segmentation/TagCrossings.h"
#include "tagmesh/segmentation/TagSuppression.h"
#include "tagmesh/segmentation/WallConfinement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace tagmesh;

namespace {

Contour2D circleContour(Eigen::Vector2d c, double r)
{
  Contour2D out;
  for (int k = 0; k < 90; ++k)
    out.points.push_back(c + r * Eigen::Vector2d(std::cos(2 * M_PI * k / 90), std::sin(2 * M_PI * k / 90)));
  return out;
}

} // namespace

TEST(WallConfinement, OutsideTheWallIsTheWallsMeanInsideItIsUntouched)
{
  // Tags everywhere; bright static ones beyond radius 21 and inside radius 9 about (32, 32).
  const int n = 64;
  FloatImage img(n, n);
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) {
      const double r = std::hypot(u - 32.0, v - 32.0);
      img.at(u, v) = static_cast<float>(r > 21 || r < 9 ? 1000 : 100 + 10 * std::sin(0.9 * u));
    }
  const Contour2D endo = circleContour({32, 32}, 10), epi = circleContour({32, 32}, 20);
  const FloatImage out = confinedToWall(img, endo, epi);
  double sum = 0;
  int kept = 0;
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) {
      const double r = std::hypot(u - 32.0, v - 32.0);
      if (r > 10.6 && r < 19.4)
        EXPECT_EQ(out.at(u, v), img.at(u, v)) << u << "," << v;
      if (out.at(u, v) == img.at(u, v)) {
        EXPECT_TRUE(r >= 9 && r <= 21) << u << "," << v << ": kept " << r << " px from the centre";
        sum += img.at(u, v);
        ++kept;
      }
    }
  ASSERT_GT(kept, 900);
  const float mean = static_cast<float>(sum / kept);
  EXPECT_NEAR(out.at(0, 0), mean, 1e-3);  // outside the epicardium
  EXPECT_NEAR(out.at(32, 32), mean, 1e-3); // in the blood
  EXPECT_NEAR(mean, 100, 1.0);
  // The apical cap (no endocardium) keeps its centre; no epicardium keeps everything.
  EXPECT_EQ(confinedToWall(img, Contour2D{}, epi).at(32, 32), 1000.f);
  EXPECT_EQ(confinedToWall(img, endo, Contour2D{}).data, img.data);
}

TEST(WallConfinement, CrossingsNearTheEpicardiumAreFoundWhereTheMovedWallPutThemNotPulledByStaticTags)
{
  // The wall (radii 10 to 24 about (48, 48)) moved half a spacing along u; the tags beyond it
  // and in the blood stand where they were laid. Newton from half a pixel off the wall's
  // crossings 4 px and 0.6 px inside the epicardium lands on them with the modulation
  // confined to the wall; without, the static tags beyond pull the first 0.24 px off and
  // leave no crossing to converge on for the second (the marker would be lost).
  const int n = 96;
  const double spacing = 6, moved = 3;
  const Eigen::Vector2d c(48, 48);
  FloatImage img(n, n);
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) {
      const double r = std::hypot(u - c.x(), v - c.y());
      const double s = r >= 10 && r <= 24 ? moved : 0;
      img.at(u, v) = static_cast<float>(0.5 + std::abs(std::sin(M_PI * v / spacing)) *
                                                  std::abs(std::sin(M_PI * (u - s) / spacing)));
    }
  const auto nearestCrossingAt = [&](double radius) { // the wall's crossing nearest that radius
    Eigen::Vector2d best(0, 0);
    for (int a = -8; a <= 8; ++a)
      for (int b = -8; b <= 8; ++b) {
        const Eigen::Vector2d p(c.x() + moved + spacing * a, c.y() + spacing * b);
        if (std::abs((p - c).norm() - radius) < std::abs((best - c).norm() - radius))
          best = p;
      }
    return best;
  };
  const std::vector<TagFamily> fam = {{spacing, 0.0}, {spacing, 90.0}};
  const auto open = gaborTagResponses(img, fam);
  const auto confined = gaborTagResponses(confinedToWall(img, circleContour(c, 10), circleContour(c, 24)), fam);
  const auto offBy = [](const std::vector<TagFamilyResponse>& r, const Eigen::Vector2d& crossing) {
    Eigen::Vector2d p = crossing + Eigen::Vector2d(0.5, -0.5);
    return refineTagCrossing(r[0], r[1], p) ? (p - crossing).norm() : INFINITY;
  };
  const Eigen::Vector2d deep = nearestCrossingAt(20), edge = nearestCrossingAt(23.5);
  ASSERT_NEAR((deep - c).norm(), 20, 0.5);
  ASSERT_NEAR((edge - c).norm(), 23.4, 0.2);
  EXPECT_LT(offBy(confined, deep), 0.1);
  EXPECT_GT(offBy(open, deep), 0.2); // what the confinement is for
  EXPECT_LT(offBy(confined, edge), 0.6);
  EXPECT_FALSE(std::isfinite(offBy(open, edge)));
}

TEST(WallConfinement, TheWallIsThePixelsTheMarkersInsideTestPutsInIt)
{
  // An oval epicardium and an off-centre endocardium with vertices between pixel centres:
  // every pixel is kept exactly when insideMyocardium says its centre is in the wall.
  const int n = 48;
  FloatImage img(n, n);
  for (std::size_t k = 0; k < img.data.size(); ++k)
    img.data[k] = static_cast<float>(k % 7); // no pixel equals the mean by chance (it is not whole)
  Contour2D endo, epi;
  for (int k = 0; k < 37; ++k) {
    const double a = 2 * M_PI * k / 37;
    epi.points.emplace_back(24.3 + 17.7 * std::cos(a), 23.6 + 13.2 * std::sin(a));
    endo.points.emplace_back(25.1 + 7.4 * std::cos(a), 22.9 + 6.1 * std::sin(a));
  }
  const FloatImage out = confinedToWall(img, endo, epi);
  int wall = 0;
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) {
      const bool in = insideMyocardium(endo, epi, Eigen::Vector2d(u, v));
      wall += in;
      EXPECT_EQ(out.at(u, v) == img.at(u, v), in) << u << "," << v;
    }
  EXPECT_GT(wall, 400);
}

TEST(WallConfinement, TheWallsOwnLevelLeavesNoEdgeInTheModulationNorPullOnTheCrossingsBesideIt)
{
  // A tagged wall (radii 10 to 24 about (48, 48), level 100) between untagged bright blood
  // (300) and dark surroundings (30), de-tagged by the notches the segmentation uses. Divided
  // by the de-tagged image, the wall's pixels beside the blood dip and those beside the
  // surroundings rise (its edges are blurred across the tags); divided by the wall's own
  // level they are the tags alone, and Newton finds the crossings a pixel or two inside
  // either edge where they are.
  const int n = 96;
  const double spacing = 6;
  const Eigen::Vector2d c(48.3, 47.6);
  const auto tags = [&](double u, double v) {
    return 0.2 + 0.8 * std::abs(std::sin(M_PI * (u - 1.7) / spacing)) * std::abs(std::sin(M_PI * (v - 2.9) / spacing));
  };
  FloatImage img(n, n);
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) {
      const double r = std::hypot(u - c.x(), v - c.y());
      img.at(u, v) = static_cast<float>(r < 10 ? 300 : r <= 24 ? 100 * tags(u, v) : 30);
    }
  const std::vector<TagFamily> fam = {{spacing, 0.0}, {spacing, 90.0}};
  const FloatImage detagged = suppressTags(img, fam);
  const Contour2D endo = circleContour(c, 10), epi = circleContour(c, 24);
  const FloatImage before = confinedToWall(tagModulation(img, detagged), endo, epi);
  const FloatImage after = wallModulation(img, detagged, endo, epi, spacing);
  // Each modulation against the tags, scaled by its median ratio to them over the wall.
  std::vector<double> ratioBefore, ratioAfter;
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u)
      if (insideMyocardium(endo, epi, Eigen::Vector2d(u, v))) {
        ratioBefore.push_back(before.at(u, v) / tags(u, v));
        ratioAfter.push_back(after.at(u, v) / tags(u, v));
      }
  const auto spread = [](std::vector<double> x) {
    std::sort(x.begin(), x.end());
    return (x.back() - x.front()) / x[x.size() / 2];
  };
  EXPECT_LT(spread(ratioAfter), 0.2);
  EXPECT_GT(spread(ratioBefore), 1.0);
  // Crossings 1-2 px inside each edge, Newton from half a pixel off.
  const auto rb = gaborTagResponses(before, fam), ra = gaborTagResponses(after, fam);
  double worstBefore = 0, worstAfter = 0;
  int crossings = 0;
  for (int a = -8; a <= 8; ++a)
    for (int b = -8; b <= 8; ++b) {
      const Eigen::Vector2d q(1.7 + spacing * a, 2.9 + spacing * b);
      const double r = (q - c).norm();
      if (!((r > 10.8 && r < 13) || (r > 21 && r < 23.2)))
        continue;
      ++crossings;
      for (auto [resp, worst] : {std::pair{&rb, &worstBefore}, std::pair{&ra, &worstAfter}}) {
        Eigen::Vector2d p = q + Eigen::Vector2d(0.5, -0.5);
        *worst = std::max(*worst, refineTagCrossing((*resp)[0], (*resp)[1], p) ? (p - q).norm() : INFINITY);
      }
    }
  ASSERT_GE(crossings, 5);
  EXPECT_LT(worstAfter, 0.2);
  EXPECT_LT(worstAfter, 0.75 * worstBefore);
}
