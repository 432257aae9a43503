// The fold check and the sliver relaxation on spheres with known defects.
#include "tagmesh/deformation/FoldFreeFit.h"
#include "tagmesh/deformation/MeshConnectivity.h"
#include "tagmesh/deformation/SliverRelaxation.h"
#include "tagmesh/deformation/SurfaceFolds.h"
#include "tagmesh/deformation/TriangleQuality.h"
#include "tagmesh/test/Shapes.h"

#include <gtest/gtest.h>

using namespace tagmesh;

namespace {

/// The vertex of `m` nearest `x`.
Eigen::Index nearestVertex(const TriangleMesh& m, const Eigen::Vector3d& x)
{
  Eigen::Index best = 0;
  (m.V.rowwise() - x.transpose()).rowwise().squaredNorm().minCoeff(&best);
  return best;
}

} // namespace

TEST(SurfaceFolds, ASphereIsSound)
{
  const TriangleMesh s = test::icosphere(3, 20.0);
  const SurfaceFolds f = surfaceFolds(s, &s);
  EXPECT_TRUE(f.sound()) << f.problem();
  EXPECT_EQ(f.problem(), "");
  EXPECT_GT(f.minRadiusRatio, 0.6);
}

TEST(SurfaceFolds, AVertexPushedThroughTheOtherSideCrossesTriangles)
{
  const TriangleMesh s = test::icosphere(3, 20.0);
  TriangleMesh m = s;
  const Eigen::Index v = nearestVertex(m, Eigen::Vector3d(0, 0, 20));
  m.V.row(v) = Eigen::RowVector3d(0, 0, -25); // a spike through the far wall
  const SurfaceFolds f = surfaceFolds(m, &s);
  EXPECT_GT(f.selfIntersecting, 0);
  EXPECT_GT(f.flipped, 0); // its triangles now face the other way
  EXPECT_FALSE(f.sound());
  EXPECT_NE(f.problem().find("self-intersecting"), std::string::npos) << f.problem();
}

TEST(SurfaceFolds, AVertexSlidPastItsNeighbourTurnsTrianglesOver)
{
  const TriangleMesh s = test::icosphere(3, 20.0);
  TriangleMesh m = s;
  const auto c = MeshConnectivity::build(m.F, m.V.rows());
  const int v = 100, a = c->ring[c->ringStart[v]];
  // Along the sphere past its neighbour a, by half an edge: the triangles between fold over.
  m.V.row(v) = (m.V.row(a) + 0.5 * (m.V.row(a) - m.V.row(v))).normalized() * 20.0;
  const SurfaceFolds f = surfaceFolds(m, &s);
  EXPECT_GT(f.flipped, 0);
  EXPECT_FALSE(f.sound());
  EXPECT_EQ(surfaceFolds(m, nullptr).flipped, 0); // without a reference no flips are counted
}

TEST(SliverRelaxation, MovesSliversAlongTheSurfaceAndKeepsItsShape)
{
  const double r = 20.0;
  const TriangleMesh s = test::icosphere(3, r);
  TriangleMesh m = s;
  // A vertex slid onto its neighbour's edge: nearly collinear triangles, still on the sphere.
  const auto c = MeshConnectivity::build(m.F, m.V.rows());
  const int v = 100, a = c->ring[c->ringStart[v]];
  const Eigen::Vector3d moved = (0.1 * m.V.row(v) + 0.9 * m.V.row(a)).transpose().normalized() * r;
  m.V.row(v) = moved.transpose();
  ASSERT_LT(radiusRatios(m).minCoeff(), 0.2);
  const SliverRelaxation out = relaxSlivers(m, *c);
  TriangleMesh relaxed = m;
  relaxed.V = out.V;
  EXPECT_GE(radiusRatios(relaxed).minCoeff(), 0.3);
  EXPECT_GT(out.movedVertices, 0);
  // Tangential moves: every vertex stays within 0.2 mm of the sphere (edges are about 3.5 mm).
  EXPECT_LT((relaxed.V.rowwise().norm().array() - r).abs().maxCoeff(), 0.2);
  EXPECT_TRUE(surfaceFolds(relaxed, &s).sound());
}

TEST(SliverRelaxation, NoVertexIsMovedBeyondTheLimit)
{
  const TriangleMesh s = test::icosphere(3, 20.0);
  TriangleMesh m = s;
  const auto c = MeshConnectivity::build(m.F, m.V.rows());
  // Flatten the cap above z = 15 onto the plane, as the base limit does: slivers at its rim.
  Plane limit;
  limit.point = Eigen::Vector3d(0, 0, 15);
  limit.normal = Eigen::Vector3d::UnitZ();
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    m.V(i, 2) = std::min(m.V(i, 2), 15.0);
  const SliverRelaxation out = relaxSlivers(m, *c, limit);
  EXPECT_LE(out.V.col(2).maxCoeff(), 15.0 + 1e-9);
  TriangleMesh relaxed = m;
  relaxed.V = out.V;
  EXPECT_GE(radiusRatios(relaxed).minCoeff(), radiusRatios(m).minCoeff());
}

TEST(FoldFreeFit, LowersTheLandmarksNearAFoldBeforeAllOfThem)
{
  // Every 4th vertex of a sphere held where it is, one pulled past its neighbour along the
  // surface (a landmark the others contradict): interpolated (weight 100), the fit turns
  // triangles over there. The fit lowers the landmarks near those triangles, keeps the
  // weight of the rest, and ships a sound surface that still meets them.
  const TriangleMesh s = test::icosphere(3, 20.0);
  const auto c = MeshConnectivity::build(s.F, s.V.rows());
  const int v = 100, a = c->ring[c->ringStart[v]];
  std::vector<SurfacePoint> landmarks;
  std::vector<Eigen::Vector3d> targets;
  for (int i = 0; i < s.V.rows(); i += 4)
    if (i != v && i != a) {
      landmarks.push_back(SurfacePoint::atVertex(i));
      targets.push_back(s.V.row(i).transpose());
    }
  landmarks.push_back(SurfacePoint::atVertex(v));
  targets.push_back((s.V.row(a) + 1.0 * (s.V.row(a) - s.V.row(v))).normalized().transpose() * 20.0);
  Eigen::MatrixX3d T(static_cast<Eigen::Index>(targets.size()), 3);
  for (std::size_t k = 0; k < targets.size(); ++k)
    T.row(static_cast<Eigen::Index>(k)) = targets[k].transpose();
  SurfaceFitOptions o;
  o.slide = false;
  o.relaxSlivers = false;
  const PreparedModel pm = prepareSurfaceFit(s, o);
  const SurfaceFit plain = fitSurface(pm, landmarks, T, o);
  ASSERT_FALSE(surfaceFolds(plain.fitted, &plain.aligned).sound()) << "the case must fold without the remedy";
  const FoldFreeFit f = fitSurfaceFoldFree(pm, landmarks, T, o, std::nullopt, {});
  ASSERT_GE(f.attempts.size(), 2u);
  const FitAttempt& shipped = f.attempts.back();
  EXPECT_TRUE(shipped.sound) << shipped.problem();
  EXPECT_EQ(shipped.weight, o.lsd.weight); // the rest kept their weight
  EXPECT_GT(shipped.lowered, 0);
  EXPECT_LT(shipped.lowered, 20);
  // The landmarks far from the fold are met as before.
  const Eigen::VectorXd r = (surfacePointPositions(f.fit.landmarks, f.fit.fitted) - T).rowwise().norm();
  double far = 0;
  for (std::size_t k = 0; k + 1 < landmarks.size(); ++k)
    if ((targets[k] - s.V.row(v).transpose()).norm() > 15)
      far = std::max(far, r[static_cast<Eigen::Index>(k)]);
  EXPECT_LT(far, 0.05);
}
