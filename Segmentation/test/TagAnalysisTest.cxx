// Tag analysis on analytic images whose tag lines and crossings are known exactly.
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/GaborFilterBank.h"
#include "tagmesh/segmentation/HalfLevelEdge.h"
#include "tagmesh/segmentation/PolarPath.h"
#include "tagmesh/segmentation/ShortAxisBoundary.h"
#include "tagmesh/segmentation/TagCrossings.h"
#include "tagmesh/segmentation/TagLattice.h"
#include "tagmesh/segmentation/TagSpectrum.h"
#include "tagmesh/segmentation/TagSuppression.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tagmesh;

namespace {

// 1-1 SPAMM-like grid: |sin(pi d / s)| per family, d the distance across the lines from
// (u0, v0); dark centre lines at d = k s.
FloatImage gridImage(int n, double spacing, double angle1, double angle2, double u0, double v0, bool second = true)
{
  FloatImage img(n, n);
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) {
      double m = 100;
      for (double a : second ? std::vector<double>{angle1, angle2} : std::vector<double>{angle1}) {
        double ku, kv;
        waveVector({spacing, a}, ku, kv);
        m *= std::abs(std::sin(M_PI * (ku * (u - u0) + kv * (v - v0))));
      }
      img.at(u, v) = static_cast<float>(m + 50);
    }
  return img;
}

} // namespace

TEST(TagSpectrum, EstimatesSpacingAndAnglesOfAGrid)
{
  const TagSpectrumEstimate e = estimateTagFamilies(gridImage(128, 6.0, 30.0, 120.0, 3.3, 1.7));
  ASSERT_EQ(e.families.size(), 2u);
  for (const TagFamily& f : e.families)
    EXPECT_NEAR(f.spacing, 6.0, 0.12);
  const double a = std::min(e.families[0].angle, e.families[1].angle);
  const double b = std::max(e.families[0].angle, e.families[1].angle);
  EXPECT_NEAR(a, 30.0, 1.0);
  EXPECT_NEAR(b, 120.0, 1.0);
}

TEST(TagSpectrum, FindsOneFamilyForLinesAndNoneForAnUntaggedImage)
{
  EXPECT_EQ(estimateTagFamilies(gridImage(128, 7.0, 0.0, 0.0, 0, 2.5, false)).families.size(), 1u);
  FloatImage disc(128, 128, 20.f);
  for (int v = 0; v < 128; ++v)
    for (int u = 0; u < 128; ++u)
      if (std::hypot(u - 64, v - 60) < 25)
        disc.at(u, v) = 200.f;
  EXPECT_TRUE(estimateTagFamilies(disc).families.empty());
}

TEST(GaborFilterBank, PhaseIsPiOnTheTagCentreLines)
{
  const double s = 5.0;
  const FloatImage img = gridImage(96, s, 45.0, 135.0, 40.2, 47.9, false);
  const auto r = gaborTagResponses(img, {{s * 1.1, 48.0}}); // nominal off by 10 % and 3 degrees
  double ku, kv;
  waveVector({s, 45.0}, ku, kv);
  // Points on the line through (40.2, 47.9) and on the line two spacings further.
  for (double k : {0.0, 2.0})
    for (double t : {-6.0, 0.0, 7.0}) {
      const Eigen::Vector2d p = Eigen::Vector2d(40.2, 47.9) + k * s * Eigen::Vector2d(ku, kv).normalized() +
                                t * Eigen::Vector2d(-kv, ku).normalized();
      EXPECT_NEAR(std::abs(responsePhase(r[0], p)), M_PI, 0.05) << p.transpose();
    }
}

TEST(TagCrossings, NewtonFindsTheExactGridCrossings)
{
  const double s = 5.0;
  const FloatImage img = gridImage(96, s, 45.0, 135.0, 47.3, 45.6);
  const auto r = gaborTagResponses(img, {{s, 45.0}, {s, 135.0}});
  Eigen::Vector2d p(48.6, 44.1);
  ASSERT_TRUE(refineTagCrossing(r[0], r[1], p));
  EXPECT_NEAR(p.x(), 47.3, 0.02);
  EXPECT_NEAR(p.y(), 45.6, 0.02);
  // All crossings inside a ring: each within 0.05 px of the lattice.
  Contour2D epi, endo;
  for (int k = 0; k < 64; ++k) {
    const double a = 2 * M_PI * k / 64;
    epi.points.emplace_back(48 + 25 * std::cos(a), 48 + 25 * std::sin(a));
    endo.points.emplace_back(48 + 12 * std::cos(a), 48 + 12 * std::sin(a));
  }
  const auto found = detectTagCrossings(r[0], r[1], endo, epi);
  // Lattice points in the ring: area pi (25^2 - 12^2) / s^2 = about 60.
  EXPECT_GT(found.size(), 50u);
  EXPECT_LT(found.size(), 70u);
  double ku, kv, lu, lv;
  waveVector({s, 45.0}, ku, kv);
  waveVector({s, 135.0}, lu, lv);
  for (const auto& q : found) {
    const double i = ku * (q.x() - 47.3) + kv * (q.y() - 45.6), j = lu * (q.x() - 47.3) + lv * (q.y() - 45.6);
    EXPECT_NEAR(i, std::round(i), 0.05 / s);
    EXPECT_NEAR(j, std::round(j), 0.05 / s);
  }
}

// At under 3 px per tag period the phase turns by over 120 degrees from pixel to pixel:
// Newton must still reach every crossing of a strained grid (its spacing 6 % off the
// nominal) from a start a third of a pixel off, to within a tenth of a pixel (the grid's
// own harmonics alias at this spacing).
TEST(TagCrossings, NewtonReachesEveryCrossingAtUnderThreePixelsPerTag)
{
  for (const double s : {2.6, 3.0}) {
    const double u0 = 47.3, v0 = 45.6;
    const FloatImage img = gridImage(96, s, 30.0, 120.0, u0, v0);
    const auto r = gaborTagResponses(img, {{s * 1.06, 30.0}, {s * 1.06, 120.0}});
    double ku, kv, lu, lv;
    waveVector({s, 30.0}, ku, kv);
    waveVector({s, 120.0}, lu, lv);
    const Eigen::Matrix2d K = (Eigen::Matrix2d() << ku, kv, lu, lv).finished();
    int reached = 0, tried = 0;
    for (int i = -5; i <= 5; ++i)
      for (int j = -5; j <= 5; ++j) {
        const Eigen::Vector2d q = Eigen::Vector2d(u0, v0) + K.inverse() * Eigen::Vector2d(i, j);
        Eigen::Vector2d p = q + Eigen::Vector2d(0.25, -0.2);
        ++tried;
        reached += refineTagCrossing(r[0], r[1], p) && (p - q).norm() < 0.1;
      }
    EXPECT_EQ(reached, tried) << "spacing " << s;
  }
}

TEST(TagLattice, ItsCrossingsInARingAreTheExactLatticePointsInIt)
{
  // Every lattice point inside the ring, each where the analytic grid has it, to 0.01 px.
  const double s = 5.0;
  const FloatImage img = gridImage(96, s, 30.0, 120.0, 47.3, 45.6);
  const auto r = gaborTagResponses(img, {{s, 30.0}, {s, 120.0}});
  Contour2D epi, endo;
  for (int k = 0; k < 64; ++k) {
    const double a = 2 * M_PI * k / 64;
    epi.points.emplace_back(48 + 25 * std::cos(a), 48 + 25 * std::sin(a));
    endo.points.emplace_back(48 + 12 * std::cos(a), 48 + 12 * std::sin(a));
  }
  const auto lattice = fitTagLattice(detectTagCrossings(r[0], r[1], endo, epi), {s, 30.0}, {s, 120.0});
  ASSERT_TRUE(lattice);
  EXPECT_LT(lattice->rms, 0.05);
  const auto found = latticeCrossings(*lattice, r[0], r[1], endo, epi);
  double ku, kv, lu, lv;
  waveVector({s, 30.0}, ku, kv);
  waveVector({s, 120.0}, lu, lv);
  Eigen::Matrix2d K;
  K << ku, kv, lu, lv;
  std::size_t expected = 0;
  for (int i = -12; i <= 12; ++i)
    for (int j = -12; j <= 12; ++j)
      expected += insideMyocardium(endo, epi, Eigen::Vector2d(47.3, 45.6) + K.inverse() * Eigen::Vector2d(i, j));
  EXPECT_EQ(found.size(), expected);
  for (const auto& q : found) {
    const Eigen::Vector2d ij = K * (q - Eigen::Vector2d(47.3, 45.6));
    EXPECT_NEAR(ij.x(), std::round(ij.x()), 0.01 / s);
    EXPECT_NEAR(ij.y(), std::round(ij.y()), 0.01 / s);
  }
}

TEST(TagCrossings, TheLinesCrossedBetweenTwoCrossingsAreTheirIndexDifference)
{
  // A 45/135 degree grid of 5 px: from the crossing at (47.3, 45.6) to the one 3 lines on in
  // the first family and 2 back in the second, back again, and to the point half way to the
  // first family's next line. Signed along each family's wave vector.
  const double s = 5.0;
  const FloatImage img = gridImage(96, s, 45.0, 135.0, 47.3, 45.6);
  const auto r = gaborTagResponses(img, {{s, 45.0}, {s, 135.0}});
  double ku, kv, lu, lv;
  waveVector({s, 45.0}, ku, kv);
  waveVector({s, 135.0}, lu, lv);
  const Eigen::Vector2d k(ku, kv), l(lu, lv);
  const Eigen::Vector2d from(47.3, 45.6);
  const Eigen::Vector2d to = from + 3 * s * s * k - 2 * s * s * l; // |k| = 1 / s, k and l orthogonal
  EXPECT_NEAR(tagLinesCrossed(r[0], from, to), 3.0, 0.02);
  EXPECT_NEAR(tagLinesCrossed(r[1], from, to), -2.0, 0.02);
  EXPECT_NEAR(tagLinesCrossed(r[0], to, from), -3.0, 0.02);
  const Eigen::Vector2d half = from + 0.5 * s * s * k; // half way to the next line of the first family
  EXPECT_NEAR(tagLinesCrossed(r[0], from, half), 0.5, 0.02);
  EXPECT_NEAR(tagLinesCrossed(r[1], from, half), 0.0, 0.02);
}

TEST(TagSuppression, RemovesTheGridAndKeepsTheMean)
{
  const FloatImage img = gridImage(96, 5.0, 45.0, 135.0, 10, 10);
  const FloatImage d = suppressTags(img, {{5.0, 45.0}, {5.0, 135.0}});
  // The pattern swings 100 from line centre to square centre; what is left are its higher
  // harmonics (not notched), a fraction of that, around the unchanged mean.
  double lo = 1e9, hi = -1e9, mean = 0, meanD = 0, n = 0;
  for (int v = 20; v < 76; ++v)
    for (int u = 20; u < 76; ++u) {
      lo = std::min<double>(lo, d.at(u, v));
      hi = std::max<double>(hi, d.at(u, v));
      mean += img.at(u, v);
      meanD += d.at(u, v);
      n += 1;
    }
  EXPECT_LT(hi - lo, 0.25 * 100);
  EXPECT_NEAR(meanD / n, mean / n, 0.02 * mean / n);
}

TEST(PolarPath, FollowsTheCheapestRowAndClosesTheLoop)
{
  // Cheapest row 10 + 3 sin(angle): a smooth closed curve within the jump limit.
  std::vector<std::vector<double>> cost(64, std::vector<double>(30, 1.0));
  for (int k = 0; k < 64; ++k)
    cost[k][static_cast<int>(std::lround(10 + 3 * std::sin(2 * M_PI * k / 64)))] = 0;
  const auto path = minimalPolarPath(cost, 1, 0.01, true);
  for (int k = 0; k < 64; ++k)
    EXPECT_EQ(path[k], static_cast<int>(std::lround(10 + 3 * std::sin(2 * M_PI * k / 64))));
  EXPECT_THROW(minimalPolarPath({}, 1, 0.0, true), Error);
  // Per-column limits: a peak of 6 rows over two columns is reached only where allowed.
  std::vector<std::vector<double>> peak(9, std::vector<double>(20, 1.0));
  for (int k = 0; k < 9; ++k)
    peak[k][k == 4 ? 16 : 10] = -1;
  std::vector<int> jumps(9, 1);
  EXPECT_EQ(minimalPolarPath(peak, jumps, 0.01, false)[4], 10); // cuts across the peak
  jumps[4] = jumps[5] = 6;
  EXPECT_EQ(minimalPolarPath(peak, jumps, 0.01, false)[4], 16);
  EXPECT_THROW(minimalPolarPath(peak, std::vector<int>(8, 1), 0.01, false), Error);
}

TEST(ShortAxisBoundary, ThinWallBeyondABlurredEndocardialEdge)
{
  // Apical slice: pool r < 9 whose edge is blurred (sigma 2 px, as wide-spaced de-tagging
  // leaves it), a thin wall to r = 14 and a weak outer edge. The endocardial edge's tail is
  // steeper than the epicardial edge just beyond the minimum wall; the epicardium must still
  // be found at r = 14.
  FloatImage img(80, 80);
  for (int v = 0; v < 80; ++v)
    for (int u = 0; u < 80; ++u) {
      const double r = std::hypot(u - 40.2, v - 39.7);
      const double pool = 0.5 * std::erfc((r - 9.0) / (2.0 * M_SQRT2)); // 1 inside, 0 outside
      img.at(u, v) = static_cast<float>(r < 14 ? 300 + 400 * pool : 200);
    }
  const ShortAxisBoundary b = shortAxisBoundary(img, {40, 40}, 1.4);
  ASSERT_FALSE(b.endo.empty());
  for (const auto& p : b.endo.points)
    EXPECT_NEAR(std::hypot(p.x() - 40.2, p.y() - 39.7), 9.0, 0.75);
  for (const auto& p : b.epi.points)
    EXPECT_NEAR(std::hypot(p.x() - 40.2, p.y() - 39.7), 14.0, 0.75);
}

TEST(ShortAxisBoundary, FindsTheWallOfAnAnalyticRing)
{
  // Blood disc r < 15, wall to r < 22 (darker), darker still outside; centre off the pool centre.
  FloatImage img(100, 100);
  for (int v = 0; v < 100; ++v)
    for (int u = 0; u < 100; ++u) {
      const double r = std::hypot(u - 50.3, v - 49.6);
      img.at(u, v) = r < 15 ? 700.f : (r < 22 ? 300.f : 80.f);
    }
  const ShortAxisBoundary b = shortAxisBoundary(img, {52, 48}, 1.0);
  ASSERT_FALSE(b.endo.empty());
  for (const auto& p : b.endo.points)
    EXPECT_NEAR(std::hypot(p.x() - 50.3, p.y() - 49.6), 15.0, 0.75);
  for (const auto& p : b.epi.points)
    EXPECT_NEAR(std::hypot(p.x() - 50.3, p.y() - 49.6), 22.0, 0.75);
  EXPECT_THROW(shortAxisBoundary(img, {-5, 48}, 1.0), Error);
}

TEST(ShortAxisBoundary, AWeakEpicardiumOffTheCavitysCentreIsFollowedRoundTheWall)
{
  // An apical slice cut obliquely: pool r < 6, the epicardium a circle of r = 13 whose centre
  // lies 1.5 or 2.5 px off the pool's (the wall 4.5-8.5 px thick round it), against an outside
  // whose step from the wall (liver, partial-volumed lung) is a sixth of the blood's. The
  // epicardium follows its own circle, not the cavity's shape at a constant thickness: on the
  // blood's edge scale it kept the full offset (1.5 px: first harmonic 1.46 px, worst ray 1.67)
  // or, at 2.5 px, fell onto the endocardial edge (mean -4.9 px). Tagged slices are searched
  // so (SegmentStudy).
  auto step = [](double x) { return 0.5 * std::erfc(-x / M_SQRT2); }; // 0 to 1 over about 2 px
  for (const double offset : {1.5, 2.5}) {
    const Eigen::Vector2d pool(40.3, 39.8), epi(40.3 + offset, 39.8), centre(40, 40);
    FloatImage img(80, 80);
    for (int v = 0; v < 80; ++v)
      for (int u = 0; u < 80; ++u) {
        const double rp = (Eigen::Vector2d(u, v) - pool).norm(), re = (Eigen::Vector2d(u, v) - epi).norm();
        img.at(u, v) = static_cast<float>(750 - 500 * step(rp - 6) - 80 * step(re - 13));
      }
    ShortAxisBoundaryOptions own;
    own.epicardialEdgeScale = true;
    const ShortAxisBoundary b = shortAxisBoundary(img, centre, 1.4, own);
    ASSERT_FALSE(b.endo.empty());
    double worst = 0, sum = 0, hc = 0, hs = 0;
    for (const auto& p : b.epi.points) {
      const double d = (p - epi).norm() - 13, a = std::atan2(p.y() - centre.y(), p.x() - centre.x());
      worst = std::max(worst, std::abs(d));
      sum += d;
      hc += d * std::cos(a);
      hs += d * std::sin(a);
    }
    const double n = b.epi.points.size();
    EXPECT_NEAR(sum / n, 0.0, 0.25) << "offset " << offset;
    EXPECT_LT(2 * std::hypot(hc, hs) / n, 0.5 * offset) << "offset " << offset; // measured 0.50, 1.15
    EXPECT_LT(worst, 0.6 * offset) << "offset " << offset;                      // measured 0.67, 1.38
  }
}

TEST(ShortAxisBoundary, EpicardiumIsTheWallsEdgeNotTheOuterEdgeOfFatBeyondIt)
{
  // Blood r < 15, wall to 22, over half the circumference a fat layer to 27 (brighter than
  // the wall, tagged at end-diastole: under the blood threshold, 500; later its tags fade,
  // 750), then lung. The fat's outer edge is the strongest edge on those rays; the
  // epicardium is still at r = 22 all round. Blurred as the de-tagging leaves edges.
  for (float fat : {500.f, 750.f}) {
    auto step = [](double x) { return 0.5 * std::erfc(-x / M_SQRT2); }; // 0 to 1 over about 2 px
    FloatImage img(100, 100);
    for (int v = 0; v < 100; ++v)
      for (int u = 0; u < 100; ++u) {
        const double r = std::hypot(u - 50.3, v - 49.6);
        const double beyondWall = v > 49.6 ? fat + (40 - fat) * step(r - 27) : 40;
        img.at(u, v) = static_cast<float>(750 - 500 * step(r - 15) + (beyondWall - 250) * step(r - 22));
      }
    const ShortAxisBoundary b = shortAxisBoundary(img, {51, 49}, 1.4);
    ASSERT_FALSE(b.endo.empty());
    for (const auto& p : b.epi.points)
      EXPECT_NEAR(std::hypot(p.x() - 50.3, p.y() - 49.6), 22.0, 1.0) << "fat " << fat << " at (" << p.x() << ", " << p.y() << ")";
    ShortAxisBoundaryOptions free; // bright layers crossed at no cost: the fat's outer edge
    free.brightWidthPx = 1e9;
    double fatSide = 0;
    int n = 0;
    for (const auto& p : shortAxisBoundary(img, {51, 49}, 1.4, free).epi.points)
      if (p.y() > 55) {
        fatSide += std::hypot(p.x() - 50.3, p.y() - 49.6);
        ++n;
      }
    EXPECT_GT(fatSide / std::max(1, n), 25.0) << "fat " << fat;
  }
}

TEST(ShortAxisBoundary, EndocardiumOfABlurredPoolIsUnbiased)
{
  // Pool r < 15 whose edge is blurred (sigma 1.5 px, as de-tagging leaves it), wall to r = 22,
  // surroundings bright enough that the Otsu threshold lies above the edge's middle (as on
  // ExampleData): the endocardium is the edge's middle, on average within 0.1 px of r = 15.
  // Counting every tissue sample crossed (edgeWidthPx = 0) put it more than 0.15 px inside.
  FloatImage img(100, 100);
  for (int v = 0; v < 100; ++v)
    for (int u = 0; u < 100; ++u) {
      const double r = std::hypot(u - 50.3, v - 49.6);
      const double pool = 0.5 * std::erfc((r - 15.0) / (1.5 * M_SQRT2));
      img.at(u, v) = static_cast<float>(r < 22 ? 300 + 400 * pool : 450);
    }
  for (double width : {1.0, 0.0}) {
    ShortAxisBoundaryOptions o;
    o.edgeWidthPx = width;
    o.halfLevelWindowPx = 0; // the search's own edge
    const ShortAxisBoundary b = shortAxisBoundary(img, {51, 49}, 1.4, o);
    ASSERT_FALSE(b.endo.empty());
    double mean = 0;
    for (const auto& p : b.endo.points)
      mean += std::hypot(p.x() - 50.3, p.y() - 49.6) / static_cast<double>(b.endo.points.size());
    if (width > 0)
      EXPECT_NEAR(mean, 15.0, 0.1);
    else
      EXPECT_LT(mean, 14.85); // the bias this option removes
  }
  // Moved to its half level, the edge is as wide as the wall's middle is from it: the wall's
  // level taken there is still 15 above the wall's own, so the half level lies 0.15 px out.
  double mean = 0;
  const ShortAxisBoundary b = shortAxisBoundary(img, {51, 49}, 1.4);
  for (const auto& p : b.endo.points)
    mean += std::hypot(p.x() - 50.3, p.y() - 49.6) / static_cast<double>(b.endo.points.size());
  EXPECT_NEAR(mean, 15.0, 0.2);
}

TEST(ShortAxisBoundary, WallThicknessIsTakenAcrossTheWallNotAlongTheRay)
{
  // A long-axis-like U: cavity within 12 px of the half-line from (60, 70) towards -v (base)
  // and of that point on the apical side, wall to 19 px, then darker. Rays from inside the
  // cavity over the apex direction +v +/- 140 degrees meet the straight walls ever more
  // obliquely towards the base (at 40 degrees at the last ray, where the wall is 1.6 times as
  // long along the ray as across it). The shape coupling compares thickness across the wall,
  // so it does not pull those rays' epicardium in: on the straight walls the epicardium is on
  // average within 1 px of 19 px (measured 0.78 px; compared along the ray, 1.51 px).
  FloatImage img(120, 140);
  for (int v = 0; v < 140; ++v)
    for (int u = 0; u < 120; ++u) {
      const double d = v <= 70 ? std::abs(u - 60.0) : std::hypot(u - 60.0, v - 70.0);
      img.at(u, v) = d < 12 ? 700.f : (d < 19 ? 300.f : 80.f);
    }
  ShortAxisBoundaryOptions o;
  o.rays = 120;
  o.startAngleDeg = 90 - 140;
  o.spanDeg = 2 * 140;
  o.maxRadiusMm = 70;
  o.maxWallMm = 30;
  const ShortAxisBoundary b = shortAxisBoundary(img, {60, 75}, 1.0, o);
  ASSERT_FALSE(b.endo.empty());
  double error = 0;
  int n = 0;
  for (const auto& p : b.epi.points) {
    const double d = p.y() <= 70 ? std::abs(p.x() - 60.0) : std::hypot(p.x() - 60.0, p.y() - 70.0);
    EXPECT_NEAR(d, 19.0, 2.0) << "at (" << p.x() << ", " << p.y() << ")";
    if (p.y() < 65) {
      error += std::abs(d - 19.0);
      ++n;
    }
  }
  ASSERT_GT(n, 10);
  EXPECT_LT(error / n, 1.0);
}

TEST(HalfLevelEdge, AnObliqueBoundaryThroughTheSlabCrossesHalfWayAtItsCentrePlane)
{
  // The boundary moves from 18 to 26 samples through the slab (200 planes), each plane's
  // step blurred by 1 sample: a ramp whose half level is the centre plane's 22, wherever
  // the search starts within the window. Levels 300 inside, 100 outside.
  std::vector<double> profile(50);
  for (int x = 0; x < 50; ++x) {
    double inside = 0;
    for (int z = 0; z < 200; ++z)
      inside += 0.5 * std::erfc((x - (18 + 8 * (z + 0.5) / 200)) / M_SQRT2) / 200;
    profile[x] = 100 + 200 * inside;
  }
  for (int at : {19, 22, 25})
    EXPECT_NEAR(halfLevelCrossing(profile, at, 4, 300, 100, 49), 22.0, 0.02) << "from " << at;
  EXPECT_EQ(halfLevelCrossing(profile, 30, 4, 300, 100, 49), 30.0); // no crossing within 4
  EXPECT_EQ(halfLevelCrossing(profile, 22, 4, 300, 100, 20), 22.0); // the samples end first
  // A rising edge (to fat): the same ramp upside down.
  for (double& p : profile)
    p = 400 - p;
  EXPECT_NEAR(halfLevelCrossing(profile, 24, 4, 100, 300, 49), 22.0, 0.02);
}

TEST(ShortAxisBoundary, AnOvalEndocardiumIsFoundOnItsEdgeOnEveryRay)
{
  // An oval pool (semi-axes 15 and 10 px, blurred by 1 px) seen from off its centre, a wall
  // 6 px thick, dark beyond. The path through the ray samples (a quarter pixel apart, each
  // step between rays costing) rounds and flattens the radii; each ray's own half level does
  // not. Distance of the endocardial points to the true oval, on average.
  auto ovalLevel = [](double u, double v) { return std::hypot((u - 40.3) / 15.0, (v - 39.6) / 10.0); };
  FloatImage img(80, 80);
  for (int v = 0; v < 80; ++v)
    for (int u = 0; u < 80; ++u) {
      double s = 0;
      for (int b = 0; b < 4; ++b)
        for (int a = 0; a < 4; ++a) {
          const double x = u + (a - 1.5) / 4, y = v + (b - 1.5) / 4, e = ovalLevel(x, y);
          s += (e < 1 ? 700 : (std::hypot((x - 40.3) / 21.0, (y - 39.6) / 16.0) < 1 ? 250 : 80)) / 16.0;
        }
      img.at(u, v) = static_cast<float>(s);
    }
  auto meanDistance = [&](double window) {
    ShortAxisBoundaryOptions o;
    o.halfLevelWindowPx = window;
    const ShortAxisBoundary b = shortAxisBoundary(img, {43, 41}, 1.4, o);
    double mean = 0;
    for (const auto& p : b.endo.points) {
      // Distance to the oval along its normal, to first order: (level - 1) / |grad level|.
      const double x = (p.x() - 40.3) / 225.0, y = (p.y() - 39.6) / 100.0;
      mean += std::abs(ovalLevel(p.x(), p.y()) - 1) * ovalLevel(p.x(), p.y()) / std::hypot(x, y) /
              static_cast<double>(b.endo.points.size());
    }
    return mean;
  };
  EXPECT_LT(meanDistance(1.0), 0.06); // measured 0.038 px
  EXPECT_GT(meanDistance(0.0), 0.1);  // the path's own: 0.127 px
}
