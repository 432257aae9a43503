// The fold check and the sliver relaxation on spheres with known defects.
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
