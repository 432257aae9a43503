// Contour attraction (ContourAttraction.h): the cut of a sphere by a plane paired with circles
// whose distance is known, the pairs it must leave out, and a fit of a sphere to an ellipsoid
// sampled by a few landmarks per slice, whose cuts follow the ellipses only with attraction.
#include "tagmesh/deformation/ContourAttraction.h"
#include "tagmesh/deformation/SurfaceDistance.h"
#include "tagmesh/deformation/SurfaceFit.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/test/Shapes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tagmesh;

namespace {

/// A circle of radius r in the plane z = h, `n` points from angle a0 to a0 + span.
Eigen::MatrixX3d circle(double r, double h, int n, double span = 2 * M_PI, bool closed = true)
{
  Eigen::MatrixX3d C(n, 3);
  for (int k = 0; k < n; ++k) {
    const double a = span * k / (closed ? n : n - 1);
    C.row(k) << r * std::cos(a), r * std::sin(a), h;
  }
  return C;
}

PlaneContours slice(double h, const Eigen::MatrixX3d& endo, const Eigen::MatrixX3d& epi, bool closed = true)
{
  PlaneContours s;
  s.slice = "z=" + std::to_string(h);
  s.plane.point = Eigen::Vector3d(0, 0, h);
  s.plane.normal = Eigen::Vector3d::UnitZ();
  s.endo = endo;
  s.epi = epi;
  s.closed = closed;
  return s;
}

const TriangleMesh kSphere = test::icosphere(4, 10.0);

} // namespace

TEST(ContourAttraction, PairsEveryCutPointWithTheNearerWall)
{
  // The sphere's cut by z = 2 has radius sqrt(96) = 9.80 (a little less on the polyhedron);
  // the epicardial circle, the cut of a sphere of radius 10.5, lies 0.51 mm outside it.
  const double h = 2.0, cut = std::sqrt(100.0 - h * h), epi = std::sqrt(10.5 * 10.5 - h * h);
  const ContourPairs p = contourPairs(kSphere, {slice(h, circle(3.0, h, 720), circle(epi, h, 720))});
  ASSERT_GT(p.points.size(), 100u);
  const Eigen::MatrixX3d at = surfacePointPositions(p.points, kSphere);
  for (Eigen::Index k = 0; k < at.rows(); ++k) {
    EXPECT_NEAR(at(k, 2), h, 1e-9);
    EXPECT_NEAR(p.targets.row(k).head<2>().norm(), epi, 1e-3);
    EXPECT_NEAR(p.distances(k), (p.targets.row(k) - at.row(k)).norm(), 1e-12);
    EXPECT_GE(p.distances(k), epi - cut - 1e-9);
    EXPECT_LE(p.distances(k), epi - cut + 0.05); // the polyhedron lies at most 0.05 mm inside
  }
  const ContourDistance d = contourDistance(kSphere, {slice(h, circle(3.0, h, 720), circle(epi, h, 720))});
  EXPECT_EQ(d.points, static_cast<int>(p.points.size()));
  EXPECT_NEAR(d.mean, p.distances.mean(), 1e-12);
}

TEST(ContourAttraction, LeavesOutFarAmbiguousAndBeyondOpenEnds)
{
  const double h = 2.0, epi = std::sqrt(10.5 * 10.5 - h * h);
  const int all = static_cast<int>(contourPairs(kSphere, {slice(h, {}, circle(epi, h, 720))}).points.size());
  // Farther than the limit.
  ContourAttractionOptions near;
  near.maxDistance = 0.3;
  EXPECT_TRUE(contourPairs(kSphere, {slice(h, {}, circle(epi, h, 720))}, near).points.empty());
  // Both walls about equally near (0.51 and 0.6 mm): which one the cut belongs to is unclear.
  EXPECT_TRUE(contourPairs(kSphere, {slice(h, circle(9.2, h, 720), circle(epi, h, 720))}).points.empty());
  // An open epicardial curve over half the circle (y >= 0): cut points beyond its ends.
  const ContourPairs half = contourPairs(kSphere, {slice(h, {}, circle(epi, h, 361, M_PI, false), false)});
  EXPECT_GT(half.points.size(), 0.4 * all);
  EXPECT_LT(half.points.size(), 0.6 * all);
  const Eigen::MatrixX3d at = surfacePointPositions(half.points, kSphere);
  EXPECT_GT(at.col(1).minCoeff(), -0.5);
  // A contour that crosses the cut instead of running along it (a radial segment through the
  // cut circle): the cut points within 1.5 mm of the crossing (their triangles face within 9
  // degrees of the segment) would be pulled sideways along the surface.
  Eigen::MatrixX3d radial(2, 3);
  radial << 5, 0, h, 15, 0, h;
  ContourAttractionOptions close;
  close.maxDistance = 1.5;
  EXPECT_TRUE(contourPairs(kSphere, {slice(h, {}, radial, false)}, close).points.empty());
  // Bad input.
  PlaneContours tilted = slice(h, {}, circle(epi, h, 72));
  tilted.plane.normal = Eigen::Vector3d(0, 0, 2);
  EXPECT_THROW(contourPairs(kSphere, {tilted}), Error);
  PlaneContours nan = slice(h, {}, circle(epi, h, 72));
  nan.epi(3, 0) = std::nan("");
  EXPECT_THROW(contourPairs(kSphere, {nan}), Error);
  ContourAttractionOptions bad;
  bad.maxDistance = 0;
  EXPECT_THROW(contourPairs(kSphere, {}, bad), Error);
}

TEST(ContourAttraction, PointScalesMultiplyTheWeight)
{
  const TriangleMesh m = test::icosphere(2, 10.0);
  const auto c = MeshConnectivity::build(m.F, m.V.rows());
  const std::vector<SurfacePoint> points = {SurfacePoint::atVertex(0), SurfacePoint::inTriangle(7, 0.2, 0.3)};
  Eigen::MatrixX3d targets(2, 3);
  targets << 0, 0, 12, 3, 4, 5;
  const Eigen::MatrixX3d delta = c->L * m.V;
  const ConstrainedLaplacian scaled(c, m, points, 10.0, "test", Eigen::Vector2d(0.5, 0.5));
  const ConstrainedLaplacian plain(c, m, points, 5.0, "test");
  EXPECT_LT((scaled.solve(delta, targets) - plain.solve(delta, targets)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_THROW(ConstrainedLaplacian(c, m, points, 10.0, "test", Eigen::Vector3d(1, 1, 1)), Error);
  EXPECT_THROW(ConstrainedLaplacian(c, m, points, 10.0, "test", Eigen::Vector2d(1, 0)), Error);
}

TEST(ContourAttraction, FitFollowsTheContoursBetweenLandmarks)
{
  // A sphere fitted to a fluted surface, radius sqrt(100 - z^2) (1 + 0.08 sin 6t), through six
  // landmarks per slice (z = -6 ... 6) where the flutes cross the sphere (sin 6t = 0): the
  // landmarks do not see the flutes, so LSD keeps the sphere; the contours do, and attraction
  // pulls the cuts onto them, and the surface between the slices follows.
  const double amp = 0.08;
  auto radius = [&](double z, double t) { return std::sqrt(100 - z * z) * (1 + amp * std::sin(6 * t)); };
  std::vector<PlaneContours> slices;
  std::vector<Eigen::Vector3d> points;
  for (double h = -6; h <= 6; h += 3) {
    Eigen::MatrixX3d flutes(360, 3);
    for (int k = 0; k < 360; ++k) {
      const double t = 2 * M_PI * k / 360;
      flutes.row(k) << radius(h, t) * std::cos(t), radius(h, t) * std::sin(t), h;
    }
    slices.push_back(slice(h, {}, flutes));
    for (int k = 0; k < 6; ++k) {
      const double t = 2 * M_PI * k / 6;
      points.emplace_back(radius(h, t) * std::cos(t), radius(h, t) * std::sin(t), h);
    }
  }
  Eigen::MatrixX3d I(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t k = 0; k < points.size(); ++k)
    I.row(static_cast<Eigen::Index>(k)) = points[k].transpose();
  const std::vector<SurfacePoint> landmarks = embedOnSurface(I, kSphere);
  SurfaceFitOptions off, on;
  off.slide = on.slide = false; // the pairs are exact: only the contours between them matter
  off.contours.rounds = 0;
  const SurfaceFit without = fitSurface(kSphere, landmarks, I, off, std::nullopt, slices);
  const SurfaceFit with = fitSurface(kSphere, landmarks, I, on, std::nullopt, slices);
  EXPECT_EQ(without.contourPoints, 0);
  EXPECT_GT(with.contourPoints, 500);
  for (const SurfaceFit* f : {&without, &with})
    EXPECT_LT((surfacePointPositions(f->landmarks, f->fitted) - I).rowwise().norm().maxCoeff(), 0.1);
  const double before = contourDistance(without.fitted, slices).mean, after = contourDistance(with.fitted, slices).mean;
  EXPECT_GT(before, 0.3) << "the case must leave the cuts off the flutes without attraction";
  EXPECT_LT(after, 0.1 * before); // measured 0.44 -> 0.005 mm
  // Ground truth between the slices too: the radial distance to the fluted surface at the
  // vertices within the slices' span.
  auto offFlutes = [&](const TriangleMesh& m) {
    double sum = 0;
    int n = 0;
    for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
      const Eigen::Vector3d x = m.V.row(i);
      if (std::abs(x.z()) > 6)
        continue;
      sum += std::abs(x.head<2>().norm() - radius(x.z(), std::atan2(x.y(), x.x())));
      ++n;
    }
    return sum / n;
  };
  EXPECT_LT(offFlutes(with.fitted), 0.2 * offFlutes(without.fitted)); // measured 0.47 -> 0.018 mm
}

TEST(ContourAttraction, AnEstimatedContourPullsOnlyToWithinItsTolerance)
{
  // The epicardial circle 0.5 mm outside the cut: with a tolerance of 0.3 mm each target lies
  // 0.3 mm from the circle towards its cut point; with 0.6 mm nothing is pulled.
  const double h = 2.0, epi = std::sqrt(10.5 * 10.5 - h * h);
  PlaneContours s = slice(h, {}, circle(epi, h, 720));
  const ContourPairs exact = contourPairs(kSphere, {s});
  s.tolerance = 0.3;
  const ContourPairs p = contourPairs(kSphere, {s});
  ASSERT_EQ(p.points.size(), exact.points.size());
  const Eigen::MatrixX3d at = surfacePointPositions(p.points, kSphere);
  for (Eigen::Index k = 0; k < at.rows(); ++k) {
    EXPECT_NEAR((p.targets.row(k) - exact.targets.row(k)).norm(), 0.3, 1e-9);
    EXPECT_NEAR((at.row(k) - p.targets.row(k)).norm(), exact.distances(k) - 0.3, 1e-9);
  }
  s.tolerance = 0.6;
  EXPECT_TRUE(contourPairs(kSphere, {s}).points.empty());
}

TEST(ContourAttraction, WithoutEpicardialTipsLeavesTheTipOutOnly)
{
  // A long-axis slice x = 0 through the sphere: open curves round its bottom (the apex, axis
  // +z), the epicardial one 0.5 mm outside the cut. Cut points within 3 mm (along z) of the
  // epicardial tip are no longer paired; every other pair stays as it was.
  auto arc = [](double r) {
    Eigen::MatrixX3d C(361, 3);
    for (int k = 0; k <= 360; ++k) {
      const double t = (-100.0 + 200.0 * k / 360.0) * M_PI / 180;
      C.row(k) << 0, r * std::sin(t), -r * std::cos(t);
    }
    return C;
  };
  PlaneContours la;
  la.slice = "LA";
  la.plane.normal = Eigen::Vector3d::UnitX();
  la.endo = arc(3.0);
  la.epi = arc(10.5);
  la.closed = false;
  const PlaneContours sa = slice(2.0, circle(3.0, 2.0, 360), circle(10.5, 2.0, 360));
  const std::vector<PlaneContours> cut = withoutEpicardialTips({la, sa}, Eigen::Vector3d::UnitZ(), 3.0);
  ASSERT_EQ(cut.size(), 3u);
  EXPECT_TRUE(cut[0].endoIsTarget);
  EXPECT_FALSE(cut[1].endoIsTarget);
  EXPECT_EQ(cut[1].endo.rows(), la.endo.rows()); // still there to tell the walls apart
  for (int h = 0; h < 2; ++h)
    EXPECT_GE(cut[h].epi.col(2).minCoeff(), -10.5 + 3.0);
  EXPECT_EQ(cut[2].epi.rows(), sa.epi.rows()); // closed contours as they were
  EXPECT_EQ(withoutEpicardialTips({la}, Eigen::Vector3d::UnitZ(), 0.0).size(), 1u);
  EXPECT_THROW(withoutEpicardialTips({la}, Eigen::Vector3d::Zero(), 3.0), Error);
  EXPECT_THROW(withoutEpicardialTips({la}, Eigen::Vector3d::UnitZ(), -1.0), Error);

  const ContourPairs all = contourPairs(kSphere, {la}), kept = contourPairs(kSphere, {cut[0], cut[1]});
  const Eigen::MatrixX3d a = surfacePointPositions(all.points, kSphere), b = surfacePointPositions(kept.points, kSphere);
  // The curve now ends at z = -7.5, where the sphere's cut (radius 10) lies at this z.
  const double edge = -10.0 * 7.5 / 10.5;
  int tipPairs = 0, nearEdge = 0, otherPairs = 0;
  for (Eigen::Index k = 0; k < a.rows(); ++k)
    (a(k, 2) < edge - 0.3 ? tipPairs : a(k, 2) <= edge + 0.3 ? nearEdge : otherPairs) += 1;
  EXPECT_GT(tipPairs, 5);
  for (Eigen::Index k = 0; k < b.rows(); ++k)
    EXPECT_GE(b(k, 2), edge - 0.3);
  EXPECT_GE(static_cast<int>(b.rows()), otherPairs);
  EXPECT_LE(static_cast<int>(b.rows()), otherPairs + nearEdge);
}
