// Global similarity, LSO, LSD and radius ratio on analytic cases.
#include "tagmesh/deformation/Laplacian.h"
#include "tagmesh/deformation/LaplacianSurfaceDeformation.h"
#include "tagmesh/deformation/MeshConnectivity.h"
#include "tagmesh/deformation/LaplacianSurfaceOptimization.h"
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/Similarity.h"
#include "tagmesh/deformation/TriangleQuality.h"
#include "tagmesh/test/Shapes.h"
#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkMeshQuality.h>
#include <vtkNew.h>

#include <iostream>
#include <map>
#include <random>

using namespace tagmesh;
using tagmesh::test::errorOf;
using tagmesh::test::icosphere;

namespace {

Eigen::MatrixX3d randomPoints(int n, std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 10.0);
  Eigen::MatrixX3d P(n, 3);
  for (int i = 0; i < n; ++i)
    P.row(i) << g(rng), g(rng), g(rng);
  return P;
}

} // namespace

TEST(GlobalSimilarity, RecoversAKnownSimilarityExactly)
{
  const Eigen::MatrixX3d S = randomPoints(50, 1);
  Similarity truth;
  truth.scale = 1.37;
  truth.rotation = Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, -1, 0.5).normalized()).toRotationMatrix();
  truth.translation = {5, -12, 40};
  const Similarity est = estimateSimilarity(S, truth.apply(S));
  EXPECT_NEAR(est.scale, truth.scale, 1e-9);
  EXPECT_LT((est.rotation - truth.rotation).norm(), 1e-9);
  EXPECT_LT((est.translation - truth.translation).norm(), 1e-9);
}

TEST(GlobalSimilarity, ReflectedOrPlanarInputStillGivesAProperRotation)
{
  const Eigen::MatrixX3d S = randomPoints(30, 2);
  Eigen::MatrixX3d mirrored = S;
  mirrored.col(0) *= -1;
  EXPECT_NEAR(estimateSimilarity(S, mirrored).rotation.determinant(), 1.0, 1e-12);
  Eigen::MatrixX3d planar = S;
  planar.col(2).setZero();
  const Similarity p = estimateSimilarity(planar, planar);
  EXPECT_NEAR(p.rotation.determinant(), 1.0, 1e-12);
  EXPECT_LT((p.rotation - Eigen::Matrix3d::Identity()).norm(), 1e-9);
}

TEST(GlobalSimilarity, CoincidentCollinearOrMismatchedLandmarksAreErrors)
{
  const Eigen::MatrixX3d S = randomPoints(10, 3);
  const Eigen::MatrixX3d same = Eigen::MatrixX3d::Constant(10, 3, 4.0);
  EXPECT_NE(errorOf([&] { estimateSimilarity(same, S); }).find("coincide"), std::string::npos);
  Eigen::MatrixX3d line(10, 3);
  for (int i = 0; i < 10; ++i)
    line.row(i) << i, 2 * i, -i;
  EXPECT_NE(errorOf([&] { estimateSimilarity(line, S); }).find("collinear"), std::string::npos);
  EXPECT_NE(errorOf([&] { estimateSimilarity(S.topRows(5), S); }).find("5 model landmarks but 10"), std::string::npos);
  Eigen::MatrixX3d bad = S;
  bad(3, 1) = NAN;
  EXPECT_NE(errorOf([&] { estimateSimilarity(S, bad); }).find("NaN"), std::string::npos);
}

TEST(LSO, EveryVertexAnchoredReturnsTheInput)
{
  const TriangleMesh m = icosphere(3, 30.0);
  std::vector<SurfacePoint> all;
  for (int i = 0; i < m.V.rows(); ++i)
    all.push_back(SurfacePoint::atVertex(i));
  for (LsoTarget target : {LsoTarget::Zero, LsoTarget::CotangentNormals, LsoTarget::NormalProjected}) {
    LsoOptions o;
    o.target = target;
    o.weight = 1e4;
    o.projectToInput = false;
    const TriangleMesh out = laplacianSurfaceOptimization(m, all, m.V, o);
    EXPECT_LT((out.V - m.V).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(LSO, RaisesTriangleQualityOfAJitteredSphereAndKeepsTheAnchors)
{
  TriangleMesh m = icosphere(3, 30.0);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 0.6);
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
    const Eigen::Vector3d n = m.V.row(i).normalized();
    Eigen::Vector3d j(g(rng), g(rng), g(rng));
    j -= j.dot(n) * n; // tangential jitter: same sphere, worse triangles
    m.V.row(i) = (30.0 * (m.V.row(i).transpose() + j).normalized()).transpose();
  }
  const double before = radiusRatios(m).mean();
  const auto anchors = strideVertices(static_cast<int>(m.V.rows()), 16);
  const Eigen::MatrixX3d targets = surfacePointPositions(anchors, m);
  LsoOptions o;
  o.projectToInput = false; // measure the Laplacian system itself
  const TriangleMesh out = laplacianSurfaceOptimization(m, anchors, targets, o);
  const double after = radiusRatios(out).mean();
  EXPECT_GT(after, before + 0.05) << before << " -> " << after;
  // Anchors are soft: they stay within a small fraction of the edge length (about 2.9 mm).
  EXPECT_LT((surfacePointPositions(anchors, out) - targets).rowwise().norm().maxCoeff(), 0.5);
  // Shape kept: vertices stay within 2.5 % of the radius (a fifth of an edge) of the sphere,
  // where membrane smoothing (delta = 0) shrinks the surface between the anchors.
  const Eigen::VectorXd r = out.V.rowwise().norm();
  EXPECT_LT((r.array() - 30.0).abs().maxCoeff(), 0.75);
  o.target = LsoTarget::Zero;
  const TriangleMesh shrunk = laplacianSurfaceOptimization(m, anchors, targets, o);
  const double keptDev = (r.array() - 30.0).abs().mean();
  const double shrink = (30.0 - shrunk.V.rowwise().norm().array()).mean();
  EXPECT_GT(shrink, 1.5 * keptDev) << "cotangent target should keep the sphere better than delta = 0";
  std::cout << "jittered sphere: mean radius ratio " << before << " -> " << after << ", |r - 30| max "
            << (r.array() - 30.0).abs().maxCoeff() << " mm, mean " << keptDev << " mm; delta = 0 shrinks by " << shrink
            << " mm\n";
}

TEST(LSD, ControlsMovedByASimilarityMoveEveryVertexByIt)
{
  const TriangleMesh m = icosphere(3, 30.0);
  const auto controls = strideVertices(static_cast<int>(m.V.rows()), 10);
  Similarity s;
  s.scale = 1.1;
  s.rotation = Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  s.translation = {3, -2, 5};
  const Eigen::MatrixX3d expected = s.apply(m.V);
  const TriangleMesh out = laplacianSurfaceDeformation(m, controls, s.apply(surfacePointPositions(controls, m)));
  const Eigen::VectorXd err = (out.V - expected).rowwise().norm();
  const Eigen::VectorXd disp = (expected - m.V).rowwise().norm();
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    EXPECT_LT(err[i], 0.01 * disp[i]) << "vertex " << i;
}

TEST(LSD, NoDisplacementIsTheIdentityAndBarycentricControlsLandWhereAsked)
{
  const TriangleMesh m = icosphere(3, 30.0);
  std::vector<SurfacePoint> controls;
  for (int f = 0; f < m.F.rows(); f += 37)
    controls.push_back(SurfacePoint::inTriangle(f, 0.2, 0.3));
  const Eigen::MatrixX3d rest = surfacePointPositions(controls, m);
  const TriangleMesh same = laplacianSurfaceDeformation(m, controls, rest);
  EXPECT_LT((same.V - m.V).cwiseAbs().maxCoeff(), 1e-9);
  // Pull one control 3 mm outwards: with a stiff weight it lands there.
  Eigen::MatrixX3d target = rest;
  target.row(0) += 3.0 * rest.row(0).normalized();
  LsdOptions o;
  o.weight = 1000;
  o.iterations = 3;
  const TriangleMesh moved = laplacianSurfaceDeformation(m, controls, target, o);
  EXPECT_LT((surfacePointPositions(controls, moved) - target).rowwise().norm().maxCoeff(), 1e-3);
}

TEST(LSD, BadControlsAreErrors)
{
  const TriangleMesh m = icosphere(1, 1.0);
  EXPECT_NE(errorOf([&] { laplacianSurfaceDeformation(m, {SurfacePoint::atVertex(0)}, Eigen::MatrixX3d::Zero(1, 3)); })
                .find("at least 3"),
            std::string::npos);
  const std::vector<SurfacePoint> c = {SurfacePoint::atVertex(0), SurfacePoint::atVertex(1),
                                       SurfacePoint::inTriangle(9999, 0.1, 0.1)};
  EXPECT_NE(errorOf([&] { laplacianSurfaceDeformation(m, c, Eigen::MatrixX3d::Zero(3, 3)); }).find("out of range"),
            std::string::npos);
  const std::vector<SurfacePoint> c2 = {SurfacePoint::atVertex(0), SurfacePoint::atVertex(1),
                                        SurfacePoint::atVertex(2)};
  EXPECT_NE(errorOf([&] { laplacianSurfaceDeformation(m, c2, Eigen::MatrixX3d::Zero(2, 3)); }).find("targets"),
            std::string::npos);
}

TEST(Laplacian, CotangentDeltaEqualsTheCotangentMatrixAndIsNormalOnASphere)
{
  TriangleMesh m = icosphere(3, 10.0);
  const auto c = MeshConnectivity::build(m.F, m.V.rows());
  const Eigen::MatrixX3d d = cotangentDelta(m, *c);
  EXPECT_LT((d - cotangentLaplacian(m) * m.V).cwiseAbs().maxCoeff(), 1e-12);
  // Mean-curvature normals of a sphere point along the radius.
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    EXPECT_GT(d.row(i).normalized().dot(m.V.row(i).normalized()), 0.999);
  // The uniform Laplacian's rows sum to zero.
  EXPECT_LT((c->L * Eigen::VectorXd::Ones(m.V.rows())).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Anchors, FarthestPointAnchorsAreSpreadWiderThanStrideAnchors)
{
  const TriangleMesh m = icosphere(3, 30.0);
  auto minGap = [&m](const std::vector<SurfacePoint>& a) {
    const Eigen::MatrixX3d P = surfacePointPositions(a, m);
    double g = 1e300;
    for (Eigen::Index i = 0; i < P.rows(); ++i)
      for (Eigen::Index j = i + 1; j < P.rows(); ++j)
        g = std::min(g, (P.row(i) - P.row(j)).norm());
    return g;
  };
  const auto stride = strideVertices(static_cast<int>(m.V.rows()), 16);
  const auto fps = farthestPointVertices(m, static_cast<int>(stride.size()));
  EXPECT_EQ(fps.size(), stride.size());
  EXPECT_GT(minGap(fps), 1.5 * minGap(stride));
}

TEST(TriangleQuality, RadiusRatioIsTheReciprocalOfVtkTriangleRadiusRatio)
{
  TriangleMesh m = icosphere(2, 10.0);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 0.8);
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    m.V.row(i) += Eigen::RowVector3d(g(rng), g(rng), g(rng));
  const Eigen::VectorXd ours = radiusRatios(m);
  vtkNew<vtkMeshQuality> q;
  q.GetPointer()->SetInputData(toPolyData(m));
  q->SetTriangleQualityMeasureToRadiusRatio();
  q->Update();
  auto* arr = vtkDoubleArray::SafeDownCast(q->GetOutput()->GetCellData()->GetArray("Quality"));
  ASSERT_NE(arr, nullptr);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    EXPECT_NEAR(ours[f], 1.0 / arr->GetValue(f), 1e-12) << f;
  // Equilateral: exactly 1.
  TriangleMesh eq;
  eq.V.resize(3, 3);
  eq.V << 0, 0, 0, 1, 0, 0, 0.5, std::sqrt(3.0) / 2, 0;
  eq.F.resize(1, 3);
  eq.F << 0, 1, 2;
  EXPECT_NEAR(radiusRatios(eq)[0], 1.0, 1e-15);
}
