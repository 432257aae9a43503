// Long-axis boundaries, LV centres and marker recovery on analytic images and point sets
// whose answer is known: the cases a real study brings that the phantom's defaults did not.
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/GaborFilterBank.h"
#include "tagmesh/segmentation/LVCentre.h"
#include "tagmesh/segmentation/LongAxisBoundary.h"
#include "tagmesh/segmentation/MarkerTracking.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tagmesh;

namespace {

// A long-axis view: blood within 20 px of the half-line from (60, 70) towards -v (the base)
// and of that point on the apical side, wall to 28 px, dark beyond. Above v = `baseV` the
// "wall" has `beyondBase`'s intensity (by default mediastinum, darker than myocardium); within
// 40 degrees of the apex (+v, seen from (60, 70)) it has `apexWall`'s.
FloatImage longAxisView(double baseV, float apexWall, float beyondBase = 120.f)
{
  FloatImage img(120, 140);
  for (int v = 0; v < 140; ++v)
    for (int u = 0; u < 120; ++u) {
      const double d = v <= 70 ? std::abs(u - 60.0) : std::hypot(u - 60.0, v - 70.0);
      const double fromApex = std::atan2(std::abs(u - 60.0), v - 70.0) * 180 / M_PI;
      float wall = v < baseV ? beyondBase : (v > 70 && fromApex < 40 ? apexWall : 300.f);
      img.at(u, v) = d < 20 ? 700.f : (d < 28 ? wall : 60.f);
    }
  return img;
}

// n SA slice planes of 100 x 100 pixels, 10 mm apart along z.
std::vector<SliceGeometry> sliceStack(int n)
{
  std::vector<SliceGeometry> g(n);
  for (int s = 0; s < n; ++s) {
    g[s].origin = {0, 0, 10.0 * s};
    g[s].columns = g[s].rows = 100;
  }
  return g;
}

LongAxisBoundaryOptions options()
{
  LongAxisBoundaryOptions o;
  o.rays.maxRadiusMm = 70;
  o.rays.maxWallMm = 30;
  return o;
}

} // namespace

TEST(LongAxisBoundary, ADarkApexIsNotTakenForTheBase)
{
  // At end-systole the apical wall can look darker than the cut that finds the base (a
  // phantom seed made the two base cuts cross there and the slice's curves a vector of
  // negative size). The curves must still run from base to base round the apex.
  // Rays from (60, 50) reach the base at v = 30 on both sides.
  const ShortAxisBoundary b = longAxisBoundary(longAxisView(30, 180.f), {60, 50}, {0, 1}, 1.0, options());
  ASSERT_GE(b.endo.points.size(), 8u);
  ASSERT_GE(b.epi.points.size(), 8u);
  double apexMost = 0;
  for (const auto& p : b.endo.points)
    apexMost = std::max(apexMost, p.y());
  EXPECT_NEAR(apexMost, 90.0, 2.0); // the endocardium's apex, 20 px beyond (60, 70)
  for (const auto& p : {b.endo.points.front(), b.endo.points.back()})
    EXPECT_NEAR(p.y(), 30.0, 4.5) << "a base end at (" << p.x() << ", " << p.y() << ")"; // measured 4.1 short
}

TEST(LongAxisBoundary, TheCurvesEndAtTheBasesCornerWhereTheWallGivesWayToTheDark)
{
  // The phantom's base: above v = 30 the blood goes on (the atrium) and the wall gives way
  // to the dark outside. The rays nearest the base cross the wall obliquely, so the dark
  // beyond its corner darkens their wall level: the cut at the first two rays below it ended
  // the curves there, 4.1 px short (a sweep study's view 4-5 mm short in systole, and a basal
  // SA frame showing the LV left out as above the base). On the darkest ray: 1.0 px beyond.
  const ShortAxisBoundary b = longAxisBoundary(longAxisView(30, 300.f, 60.f), {60, 50}, {0, 1}, 1.0, options());
  ASSERT_GE(b.endo.points.size(), 8u);
  for (const auto& p : {b.endo.points.front(), b.endo.points.back()})
    EXPECT_NEAR(p.y(), 30.0, 2.0) << "a base end at (" << p.x() << ", " << p.y() << ")";
}

TEST(LongAxisBoundary, APointedApexSeenFromMidCavityIsFollowedToItsTip)
{
  // A cavity 40 px wide that narrows as a parabola from v = 70 to its tip at v = 110, a wall
  // about 8 px thick, dark beyond; rays from (60, 68), 42 px from the tip. One pixel of
  // radius per ray (2.6 degrees apart) cut across the tip.
  FloatImage img(120, 150);
  auto halfWidth = [](double v, double w, double tip) {
    return v <= 70 ? w : w * std::sqrt(std::max(0.0, (tip - v) / (tip - 70)));
  };
  for (int v = 0; v < 150; ++v)
    for (int u = 0; u < 120; ++u) {
      const double d = std::abs(u - 60.0);
      img.at(u, v) = d < halfWidth(v, 20, 110) && v < 110 ? 700.f : (d < halfWidth(v, 28, 118) && v < 118 ? 300.f : 60.f);
    }
  for (double jump : {1.0, options().rays.apexJumpPx}) {
    LongAxisBoundaryOptions o = options();
    o.rays.apexJumpPx = jump;
    const ShortAxisBoundary b = longAxisBoundary(img, {60, 68}, {0, 1}, 1.0, o);
    ASSERT_GE(b.endo.points.size(), 8u);
    double apexMost = 0;
    for (const auto& p : b.endo.points)
      apexMost = std::max(apexMost, p.y());
    if (jump > 1)
      EXPECT_NEAR(apexMost, 110.0, 1.5); // measured 109.5
    else
      EXPECT_LT(apexMost, 105.0); // the cut this option removes (measured 102.7)
  }
}

TEST(LVCentre, ADecoyCannotTiltTheAxisAndASliceWithoutAPoolGetsItsCrossing)
{
  // Six SA slices 10 mm apart along z; slice 2 has no candidate, slice 3 a decoy 50 px off
  // the line as its best one and the true centre as its second.
  const std::vector<SliceGeometry> g = sliceStack(6);
  std::vector<std::vector<BloodPoolCandidate>> c(6);
  for (int s : {0, 1, 4, 5})
    c[s] = {BloodPoolCandidate{{50.0 + 0.2 * s, 50}, 0, 1, 1, 1}};
  c[3] = {BloodPoolCandidate{{90, 20}, 0, 1, 1, 0.9}, BloodPoolCandidate{{52, 50}, 0, 1, 1, 0.5}};
  const auto centres = chooseLVCentres(c, g, {"A", "B", "C", "D", "E", "F"});
  ASSERT_EQ(centres.size(), 6u);
  ASSERT_TRUE(centres[2]);
  EXPECT_NEAR(centres[2]->x(), 50.4, 0.5); // on the line through the others
  EXPECT_NEAR(centres[2]->y(), 50, 0.5);
  ASSERT_TRUE(centres[3]);
  EXPECT_NEAR(centres[3]->x(), 52, 1e-9);
  // Fewer than three slices with a pool: no axis, the poolless slice is left out.
  const auto two = chooseLVCentres({c[0], {}, c[1]}, {g[0], g[2], g[1]}, {"A", "C", "B"});
  EXPECT_FALSE(two[1]);
  EXPECT_THROW(chooseLVCentres({{}, {}}, {g[0], g[1]}, {"A", "B"}), Error);
}

TEST(MarkerTracking, ALostMarkerComesBackAtTheCrossingItsNeighboursCarryItTo)
{
  // An analytic grid (spacing 8 px) moved by (2.5, -1.5) px: three markers followed, one lost.
  // Its neighbours' motion predicts it within a pixel; Newton takes it to its own crossing,
  // not to a neighbour's (8 px away).
  const int n = 96;
  const double spacing = 8;
  const Eigen::Vector2d shift(2.5, -1.5);
  FloatImage img(n, n);
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) {
      double m = 100;
      for (double a : {0.0, 90.0}) {
        double ku, kv;
        waveVector({spacing, a}, ku, kv);
        m *= std::abs(std::sin(M_PI * (ku * (u - shift.x()) + kv * (v - shift.y()))));
      }
      img.at(u, v) = static_cast<float>(m + 50);
    }
  const std::vector<TagFamily> fam = {{spacing, 0.0}, {spacing, 90.0}};
  const auto r = gaborTagResponses(img, fam, {});
  std::vector<TrackedMarker> markers;
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(40, 40), Eigen::Vector2d(48, 40), Eigen::Vector2d(40, 48),
                                   Eigen::Vector2d(48, 48)}) {
    TrackedMarker m;
    m.kind = "grid";
    m.i = static_cast<int>(std::lround(p.y() / spacing)); // the lines of v (family 0), of -u (family 1)
    m.j = static_cast<int>(std::lround(-p.x() / spacing));
    m.start = p;
    m.p = p + shift;
    markers.push_back(m);
  }
  markers[3].alive = false;
  markers[3].p = markers[3].start; // lost before the grid moved
  Contour2D endo, epi; // the myocardium: the ring between radii 5 and 45 about (44, 44)
  for (int k = 0; k < 64; ++k) {
    const Eigen::Vector2d d(std::cos(2 * M_PI * k / 64), std::sin(2 * M_PI * k / 64));
    endo.points.push_back(Eigen::Vector2d(44, 44) + 5 * d);
    epi.points.push_back(Eigen::Vector2d(44, 44) + 45 * d);
  }
  endo.closed = epi.closed = true;
  recoverGridMarkers(markers, r[0], r[1], endo, epi, spacing, 0.3 * spacing);
  ASSERT_TRUE(markers[3].alive);
  EXPECT_LT((markers[3].p - (markers[3].start + shift)).norm(), 0.3);
  // With its crossing held by a live marker (moving as the others do), it stays lost.
  markers[3].alive = false;
  markers[3].p = markers[3].start;
  TrackedMarker holder = markers[0];
  holder.start = markers[3].start + Eigen::Vector2d(0.2, 0.2);
  holder.p = markers[3].start + shift;
  markers.push_back(holder);
  recoverGridMarkers(markers, r[0], r[1], endo, epi, spacing, 0.3 * spacing);
  EXPECT_FALSE(markers[3].alive);
}

TEST(MarkerTracking, ALostMarkerIsNotBroughtBackOnItsNeighboursCrossing)
{
  // A grid of 8 px moved 6 px along u. The lost marker's prediction leans on two markers
  // outside the wall that stayed at their start (held by tags that do not move with the
  // heart), so Newton takes it to the crossing 2 px short of its start, the previous line's,
  // not to its own 6 px on. A visible marker three lines away counts two lines to that
  // crossing, not three: the marker stays lost.
  const int n = 96;
  const double spacing = 8;
  FloatImage img(n, n);
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u)
      img.at(u, v) = static_cast<float>(
          50 + 100 * std::abs(std::sin(M_PI * v / spacing)) * std::abs(std::sin(M_PI * (u - 6) / spacing)));
  const auto r = gaborTagResponses(img, {{spacing, 0.0}, {spacing, 90.0}}); // lines of v, of -u
  auto marker = [spacing](Eigen::Vector2d start, Eigen::Vector2d now, bool visible) {
    TrackedMarker m;
    m.kind = "grid";
    m.i = static_cast<int>(std::lround(start.y() / spacing));
    m.j = static_cast<int>(std::lround(-start.x() / spacing));
    m.start = start;
    m.p = now;
    m.visible = visible;
    return m;
  };
  std::vector<TrackedMarker> markers = {
      marker({48, 48}, {48, 48}, true),  // the lost one (its own crossing is at (54, 48) now)
      marker({48, 40}, {48, 40}, false), // outside the wall, where the tags stand still
      marker({48, 56}, {48, 56}, false),
      marker({24, 48}, {30, 48}, true)}; // followed with the heart
  markers[0].alive = false;
  Contour2D endo, epi;
  for (int k = 0; k < 64; ++k)
    epi.points.push_back(Eigen::Vector2d(48, 48) +
                         45 * Eigen::Vector2d(std::cos(2 * M_PI * k / 64), std::sin(2 * M_PI * k / 64)));
  epi.closed = true;
  recoverGridMarkers(markers, r[0], r[1], endo, epi, spacing, 0.3 * spacing);
  EXPECT_FALSE(markers[0].alive) << markers[0].p.transpose();
}

TEST(MarkerTracking, AMarkerThatSteppedOntoTheNextCrossingIsLostItsNeighboursAreNot)
{
  // A 6 x 6 lattice of spacing 8 px, stretched 15 % along u and moved by (3, -2) px (smooth
  // motion: every marker coherent with its neighbours), except one that went 0.6 spacing
  // farther (onto the next crossing's side). Only that one is lost.
  const double spacing = 8;
  std::vector<TrackedMarker> markers;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      TrackedMarker m;
      m.kind = "grid";
      m.i = i;
      m.j = j;
      m.start = Eigen::Vector2d(20 + spacing * i, 20 + spacing * j);
      m.p = Eigen::Vector2d(20 + 1.15 * spacing * i + 3, 20 + spacing * j - 2);
      markers.push_back(m);
    }
  const std::size_t jumped = 2 * 6 + 3;
  markers[jumped].p += Eigen::Vector2d(0.6 * spacing, 0);
  dropIncoherentMarkers(markers, spacing, 0.4 * spacing);
  for (std::size_t m = 0; m < markers.size(); ++m)
    EXPECT_EQ(markers[m].alive, m != jumped) << markers[m].i << "," << markers[m].j;
}

TEST(LVCentre, TheLineOfTheRoundestPoolsWinsAndGivesTheCentreWhereNoPoolLiesOnIt)
{
  // Eight slices: on the basal four only the RV is a candidate (a crescent: score 0.2, 30 px
  // off the LV), as when the LV pool merges with its surroundings; on the apical four only
  // the LV (score 0.8). Both lines hold four slices' candidates; the LV's score more. The
  // basal slices then take the LV axis's crossing, not the RV.
  const std::vector<SliceGeometry> g = sliceStack(8);
  std::vector<std::vector<BloodPoolCandidate>> c(8);
  for (int s = 0; s < 8; ++s)
    c[s] = {s < 4 ? BloodPoolCandidate{{80, 50}, 0, 0.4, 0.6, 0.2} : BloodPoolCandidate{{50, 50}, 0, 0.9, 0.95, 0.8}};
  const auto centres = chooseLVCentres(c, g, {"1", "2", "3", "4", "5", "6", "7", "8"});
  for (int s = 0; s < 8; ++s) {
    ASSERT_TRUE(centres[s]) << "slice " << s;
    EXPECT_NEAR(centres[s]->x(), 50, 1e-6) << "slice " << s;
    EXPECT_NEAR(centres[s]->y(), 50, 1e-6) << "slice " << s;
  }
}
