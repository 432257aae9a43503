// The phantom's maps and anatomy against analytic truths.
#include "tagmesh/deformation/MeshMeasures.h"
#include "tagmesh/phantom/Random.h"
#include "tagmesh/phantom/ShellMesh.h"
#include "tagmesh/phantom/SubjectHeart.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tagmesh;
using namespace tagmesh::phantom;

namespace {

TriangleMesh mapped(const TriangleMesh& m, const SubjectHeart& h, double t)
{
  TriangleMesh out = m;
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    out.V.row(i) = h.materialToScanner(m.V.row(i).transpose(), t).transpose();
  return out;
}

} // namespace

TEST(LVShape, RealisticSizeAndAnalyticVolumes)
{
  const LVShape s;
  EXPECT_GT(s.cavityVolume() / 1000, 100.0);
  EXPECT_LT(s.cavityVolume() / 1000, 150.0);
  const double wallEquator = s.epi.b - s.endo.b;
  const double wallApex = (s.endo.zc - s.endo.a) - s.apexZ();
  EXPECT_GE(wallEquator, 8.0);
  EXPECT_LE(wallEquator, 11.0);
  EXPECT_GE(wallApex, 8.0);
  EXPECT_LE(wallApex, 11.0);
  // Full spheroid: 4/3 pi a b^2.
  EXPECT_NEAR(s.endo.capVolume(1e9), 4.0 / 3.0 * M_PI * s.endo.a * s.endo.b * s.endo.b, 1e-6);
}

TEST(Phantom, TrueSurfaceVolumeMatchesAnalyticShellInEveryFrame)
{
  // No non-rigid variation: the subject is the generic shell scaled by `scale`, and the motion
  // is incompressible, so every frame keeps scale^3 x the analytic shell volume.
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const SubjectHeart h = SubjectHeart::make(seed, 0.0, 800.0);
    const double analytic = h.shape.myocardialVolume() * std::pow(h.scale, 3);
    const ShellMesh shell = makeShellMesh(h.shape);
    ASSERT_TRUE(meshTopology(shell.mesh).closedManifold());
    for (int f = 0; f < 20; ++f) {
      const double v = enclosedVolume(mapped(shell.mesh, h, f * 40.0));
      EXPECT_NEAR(v / analytic, 1.0, 0.01) << "seed " << seed << " frame " << f;
    }
  }
}

TEST(Phantom, SubjectCavityAndEjectionFractionArePhysiological)
{
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const SubjectHeart h = SubjectHeart::make(seed, 1.0, 800.0);
    const TriangleMesh cavity = makeCavityMesh(h.shape);
    const double ed = enclosedVolume(mapped(cavity, h, 0)) / 1000;
    const double es = enclosedVolume(mapped(cavity, h, 0.35 * 800)) / 1000;
    EXPECT_GT(ed, 95.0) << seed;
    EXPECT_LT(ed, 155.0) << seed;
    EXPECT_NEAR(1 - es / ed, 0.55, 0.05) << seed;
  }
}

TEST(Phantom, ForwardAndInverseMapsAgree)
{
  const SubjectHeart h = SubjectHeart::make(5, 1.0, 800.0);
  Random rng(42);
  for (int k = 0; k < 2000; ++k) {
    // Myocardial points of the generic shell.
    const double tau = rng.uniform(0.2, 1.9), phi = rng.uniform(-M_PI, M_PI), w = rng.uniform(0, 1);
    const Spheroid& a = h.shape.endo;
    const Spheroid& b = h.shape.epi;
    const double r = (1 - w) * a.b * std::sin(tau) + w * b.b * std::sin(tau);
    const double z = std::min(-0.5, (1 - w) * (a.zc - a.a * std::cos(tau)) + w * (b.zc - b.a * std::cos(tau)));
    const Eigen::Vector3d X(r * std::cos(phi), r * std::sin(phi), z);
    const double t = rng.uniform(0, 800);
    const Eigen::Vector3d x = h.materialToScanner(X, t);
    Eigen::Vector3d back, xED;
    h.scannerToMaterial(x, t, back, xED);
    EXPECT_LT((back - X).norm(), 1e-9);
    EXPECT_LT((xED - h.materialToScanner(X, 0)).norm(), 1e-9);
  }
}

TEST(Phantom, MotionHasTheRequestedShorteningAndTwist)
{
  const SubjectHeart h = SubjectHeart::make(3, 1.0, 800.0);
  const double tes = h.endSystole * h.rrInterval;
  EXPECT_NEAR(h.contraction(0), 0.0, 1e-12);
  EXPECT_NEAR(h.contraction(tes), 1.0, 1e-12);
  // Base-apex distance shortens by 15 %.
  const Eigen::Vector3d base(0, 0, 0), apex(0, 0, h.shape.apexZ());
  const double d0 = (h.materialToScanner(base, 0) - h.materialToScanner(apex, 0)).norm();
  const double d1 = (h.materialToScanner(base, tes) - h.materialToScanner(apex, tes)).norm();
  EXPECT_NEAR(1 - d1 / d0, 0.15, 1e-9);
  // Twist: rotation of a base point relative to an apical one, about 10 degrees.
  auto angle = [&](double z, double t) {
    const Eigen::Vector3d p = h.move(h.vary(Eigen::Vector3d(30, 0, z)), h.contraction(t));
    return std::atan2(p.y(), p.x()) * 180 / M_PI;
  };
  const double twist = (angle(h.apexZ() + 1, tes) - angle(h.apexZ() + 1, 0)) - (angle(-1, tes) - angle(-1, 0));
  EXPECT_NEAR(twist, 10.0, 0.5);
}
