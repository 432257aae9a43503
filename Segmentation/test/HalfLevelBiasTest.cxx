// The half-level endocardium through the smoothing, on rings whose edges are known exactly
// (each pixel the mean of its area): with the bias taken out it lies on the ring's edge
// whatever the cavity and wall in pixels; without, it misses by up to a quarter of a pixel.
#include "tagmesh/segmentation/HalfLevelBias.h"
#include "tagmesh/segmentation/ShortAxisBoundary.h"
#include "tagmesh/segmentation/TagSuppression.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tagmesh;

namespace {

struct Ring {
  double cavity, wall;
  double spacing = 0, angle = 0; ///< a 1-1 SPAMM grid of this spacing (px) at angle and angle + 90; 0: none
};

// Blood 750, wall 350, outside 150 (tagged or not); every pixel the mean over 8 x 8 points of
// its area.
FloatImage ring(const Ring& r, const Eigen::Vector2d& c, int n = 96)
{
  std::vector<TagFamily> families;
  if (r.spacing > 0)
    families = {{r.spacing, r.angle}, {r.spacing, r.angle + 90}};
  FloatImage img(n, n);
  constexpr int kSub = 8;
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) {
      double sum = 0;
      for (int b = 0; b < kSub; ++b)
        for (int a = 0; a < kSub; ++a) {
          const double x = u + (a + 0.5) / kSub - 0.5, y = v + (b + 0.5) / kSub - 0.5;
          const double d = std::hypot(x - c.x(), y - c.y());
          double m = d < r.cavity ? 750 : d < r.cavity + r.wall ? 350 : 150;
          for (const TagFamily& f : families) {
            double ku, kv;
            waveVector(f, ku, kv);
            m *= std::abs(std::sin(M_PI * (ku * x + kv * y)));
          }
          sum += m;
        }
      img.at(u, v) = static_cast<float>(sum / (kSub * kSub));
    }
  return img;
}

double meanRadius(const Contour2D& c, const Eigen::Vector2d& centre)
{
  double sum = 0;
  for (const Eigen::Vector2d& p : c.points)
    sum += (p - centre).norm();
  return sum / static_cast<double>(c.points.size());
}

} // namespace

TEST(HalfLevelBias, AnUntaggedRingsEndocardiumLiesOnItsEdgeWhateverTheCavityAndWall)
{
  // Smoothing of a pixel moves the half level by up to a quarter of a pixel (the levels
  // either side taken where the other side's blur reaches); the model takes it out.
  const Eigen::Vector2d c(48.3, 47.6);
  double worstUncorrected = 0;
  for (const Ring& r : {Ring{8, 3.5}, Ring{10, 5}, Ring{12, 4}, Ring{17, 7}, Ring{20, 8}, Ring{6, 6}}) {
    const FloatImage img = ring(r, c);
    ShortAxisBoundaryOptions o;
    const double corrected = meanRadius(shortAxisBoundary(img, {48, 48}, 1.0, o).endo, c) - r.cavity;
    o.halfLevelBias = false;
    const double uncorrected = meanRadius(shortAxisBoundary(img, {48, 48}, 1.0, o).endo, c) - r.cavity;
    EXPECT_NEAR(corrected, 0.0, 0.03) << "cavity " << r.cavity << " wall " << r.wall << " (uncorrected "
                                      << uncorrected << ")";
    worstUncorrected = std::max(worstUncorrected, std::abs(uncorrected));
  }
  EXPECT_GT(worstUncorrected, 0.1); // the bias taken out
}

TEST(HalfLevelBias, ATaggedRingsBiasFromTheTagsIsNotTheUntaggedModels)
{
  // Why tagged images are left as found: with the smoothing off, the tags the de-tagging
  // leaves at the edges alone move the crossing by up to a fifth of a pixel (wide spacings in
  // pixels), which the untagged model does not show.
  const Eigen::Vector2d c(48.3, 47.6);
  const Ring r{17, 7, 6.3, 8};
  const std::vector<TagFamily> families{{r.spacing, r.angle}, {r.spacing, r.angle + 90}};
  ShortAxisBoundaryOptions o;
  o.smoothingSigma = 0;
  o.halfLevelBias = false;
  const double tagged = meanRadius(shortAxisBoundary(suppressTags(ring(r, c), families), {48, 48}, 1.5, o).endo, c);
  const double untagged = meanRadius(shortAxisBoundary(ring({r.cavity, r.wall}, c), {48, 48}, 1.5, o).endo, c);
  EXPECT_NEAR(untagged, r.cavity, 0.02);
  EXPECT_LT(tagged, r.cavity - 0.1);
}

TEST(HalfLevelBias, TheDrawnModelIsThePartialVolumeOfItsRing)
{
  WallModel m;
  m.centre = {20.2, 19.7};
  m.blood = 700;
  for (int k = 0; k < 48; ++k) {
    m.endo.push_back(8);
    m.epi.push_back(13);
    m.wall.push_back(300);
    m.outside.push_back(100);
  }
  const FloatImage img = drawWallModel(m, 40, 40, {0, 0});
  EXPECT_FLOAT_EQ(img.at(20, 20), 700);   // inside the cavity
  EXPECT_FLOAT_EQ(img.at(20, 30), 300);   // in the wall
  EXPECT_FLOAT_EQ(img.at(20, 36), 100);   // outside
  double total = 0;                        // the ring's intensity integral, to a fraction of a pixel
  for (float x : img.data)
    total += x - 100;
  const double expected = M_PI * 64 * 400 + M_PI * 169 * 200;
  EXPECT_NEAR(total / expected, 1.0, 0.01);
}


