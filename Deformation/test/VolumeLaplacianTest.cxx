// The tetrahedral Laplacian and the volumetric deformation on analytic cases: structure of
// the matrix, dual-cell volumes, linear precision (an affine map of the boundary is followed
// exactly inside), and reuse of the factorisation.
#include "tagmesh/deformation/BoxTetMesh.h"
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/SlabComparison.h"
#include "tagmesh/deformation/TetComponents.h"
#include "tagmesh/deformation/TetMeshing.h"
#include "tagmesh/deformation/VolumeLaplacianDeformation.h"
#include "tagmesh/deformation/FemExport.h"
#include "tagmesh/deformation/vtkTagMeshVolumeLaplacianFilter.h"
#include "tagmesh/segmentation/Error.h"

#include <gtest/gtest.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkPoints.h>

#include <cstdio>
#include <random>

using namespace tagmesh;

namespace {

const TetMesh& irregularTets()
{
  static const TetMesh t = tetrahedralize(readTriangleMesh(std::string(TAGMESH_SOURCE_DIR) + "/ExampleData/lv_model.vtp"));
  return t;
}

void expectLaplacianStructure(const TetMesh& m)
{
  const Eigen::SparseMatrix<double> L = tetCotangentLaplacian(m);
  const double scale = Eigen::VectorXd(L.diagonal()).cwiseAbs().maxCoeff();
  EXPECT_LE(Eigen::VectorXd(L * Eigen::VectorXd::Ones(m.V.rows())).cwiseAbs().maxCoeff(), 1e-12 * scale);
  EXPECT_LE((Eigen::SparseMatrix<double>(L.transpose()) - L).norm(), 1e-12 * scale);
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd x(m.V.rows());
    for (Eigen::Index i = 0; i < x.size(); ++i)
      x[i] = g(rng);
    EXPECT_LE(x.dot(L * x), 1e-9 * scale * x.squaredNorm()); // negative semi-definite
  }
  // Linear precision of the cotangent Laplacian: L applied to a linear field vanishes at
  // interior vertices.
  const std::vector<bool> boundary = tetBoundaryVertices(m);
  const Eigen::VectorXd f = m.V * Eigen::Vector3d(0.3, -1.2, 0.7);
  const Eigen::VectorXd Lf = L * f;
  for (Eigen::Index i = 0; i < Lf.size(); ++i)
    if (!boundary[i])
      ASSERT_NEAR(Lf[i], 0.0, 1e-9 * scale * f.cwiseAbs().maxCoeff()) << i;
}

void expectAffinePrecision(const TetMesh& m, LaplacianOrder order, DualCell cell)
{
  const std::vector<bool> boundary = tetBoundaryVertices(m);
  std::vector<int> constrained;
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    if (boundary[i])
      constrained.push_back(static_cast<int>(i));
  Eigen::Matrix3d A;
  A << 1.1, 0.2, -0.1, 0.05, 0.9, 0.3, -0.2, 0.1, 1.3;
  const Eigen::Vector3d b(4, -2, 7);
  auto affine = [&](const Eigen::MatrixX3d& P) { return Eigen::MatrixX3d((P * A.transpose()).rowwise() + b.transpose()); };
  Eigen::MatrixX3d targets(constrained.size(), 3);
  for (std::size_t k = 0; k < constrained.size(); ++k)
    targets.row(static_cast<Eigen::Index>(k)) = m.V.row(constrained[k]);
  const VolumeLaplacianDeformation d(m, constrained, order, cell);
  const Eigen::MatrixX3d out = d.solve(affine(targets));
  EXPECT_LE((out - affine(m.V)).cwiseAbs().maxCoeff(), 1e-6);
}

} // namespace

TEST(TetLaplacian, SymmetricZeroRowSumNegativeSemiDefiniteLinearPrecise)
{
  expectLaplacianStructure(boxTetMesh({30, 20, 10}, {6, 4, 3}));
  expectLaplacianStructure(irregularTets());
}

TEST(TetLaplacian, DualCellsSumToTheVolume)
{
  for (const TetMesh* m : {&irregularTets()}) {
    const double volume = tetQuality(*m).volume;
    for (DualCell c : {DualCell::Barycentric, DualCell::Voronoi}) {
      const Eigen::VectorXd M = tetMassDiagonal(*m, c);
      EXPECT_NEAR(M.sum(), volume, 1e-9 * volume);
      EXPECT_GT(M.minCoeff(), 0.0);
    }
  }
  // A box of Kuhn tetrahedra: every circumcentre lies on a face, the Voronoi cells are exact
  // boxes around the vertices (an interior vertex owns one cell volume).
  const TetMesh box = boxTetMesh({4, 4, 4}, {4, 4, 4});
  const Eigen::VectorXd M = tetMassDiagonal(box, DualCell::Voronoi);
  EXPECT_NEAR(M[2 + 5 * (2 + 5 * 2)], 1.0, 1e-9); // vertex (2, 2, 2)
  EXPECT_NEAR(M[0], 1.0 / 8, 1e-9);              // a corner owns an eighth
}

TEST(VolumeLaplacianDeformation, AffineBoundaryGivesTheAffineInterior)
{
  for (LaplacianOrder o : {LaplacianOrder::Single, LaplacianOrder::Bi}) {
    expectAffinePrecision(boxTetMesh({30, 20, 10}, {6, 4, 3}), o, DualCell::Voronoi);
    expectAffinePrecision(irregularTets(), o, DualCell::Voronoi);
    expectAffinePrecision(irregularTets(), o, DualCell::Barycentric);
  }
}

TEST(VolumeLaplacianDeformation, FactorisationIsReusedForNewTargets)
{
  const TetMesh m = boxTetMesh({40, 10, 10}, {8, 2, 2});
  std::vector<int> constrained;
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    if (m.V(i, 0) < 1e-9 || m.V(i, 0) > 40 - 1e-9)
      constrained.push_back(static_cast<int>(i));
  Eigen::MatrixX3d rest(constrained.size(), 3);
  for (std::size_t k = 0; k < constrained.size(); ++k)
    rest.row(static_cast<Eigen::Index>(k)) = m.V.row(constrained[k]);
  for (LaplacianOrder o : {LaplacianOrder::Single, LaplacianOrder::Bi}) {
    const VolumeLaplacianDeformation d(m, constrained, o);
    EXPECT_LE((d.solve(rest) - m.V).cwiseAbs().maxCoeff(), 1e-9); // no move, no change
    Eigen::MatrixX3d lifted = rest;
    for (std::size_t k = 0; k < constrained.size(); ++k)
      if (m.V(constrained[k], 0) > 20)
        lifted(static_cast<Eigen::Index>(k), 2) += 5;
    const Eigen::MatrixX3d a = d.solve(lifted);
    const Eigen::MatrixX3d b = VolumeLaplacianDeformation(m, constrained, o).solve(lifted);
    EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 1e-12);
    // Between a fixed end and a lifted one, the middle rises part of the way.
    for (Eigen::Index i = 0; i < m.V.rows(); ++i)
      if (std::abs(m.V(i, 0) - 20) < 1e-9) {
        EXPECT_GT(a(i, 2) - m.V(i, 2), 0.5);
        EXPECT_LT(a(i, 2) - m.V(i, 2), 4.5);
      }
  }
  EXPECT_THROW(VolumeLaplacianDeformation(m, {}, LaplacianOrder::Single), Error);
  EXPECT_THROW(VolumeLaplacianDeformation(m, {0, 0}, LaplacianOrder::Single), Error);
  EXPECT_THROW(VolumeLaplacianDeformation(m, {-1}, LaplacianOrder::Single), Error);
}

TEST(SlabComparison, VolumetricBiLaplacianMovesTheWholeSlabSurfaceMethodsOnlyItsTop)
{
  const auto results = slabComparison();
  ASSERT_EQ(results.size(), 4u);
  for (const SlabResult& r : results)
    std::printf("%-15s volume %+6.2f %%  bottom lift %6.3f mm  inverted %4d  top normals max %6.2f deg\n",
                r.method.c_str(), r.volumeChangePercent, r.bottomLift, r.invertedTets, r.maxTopNormalAngleDeg);
  const SlabResult &surfaceSingle = results[0], &surfaceBi = results[1], &volumeSingle = results[2],
                   &volumeBi = results[3];
  EXPECT_EQ(volumeBi.method, "volume bi");
  EXPECT_GT(volumeBi.bottomLift, 0.5 * 10);               // the bottom follows the push
  EXPECT_LT(std::abs(volumeBi.volumeChangePercent), 5.0); // keeps its volume within a few %
  EXPECT_EQ(volumeBi.invertedTets, 0);
  EXPECT_LT(surfaceSingle.bottomLift, 0.1 * 10); // surface methods leave the bottom nearly as it was
  EXPECT_LT(surfaceBi.bottomLift, 0.1 * 10);
  // The bi-Laplacian's transition is smoother than the single Laplacian's.
  EXPECT_LT(volumeBi.maxTopNormalAngleDeg, volumeSingle.maxTopNormalAngleDeg);
}

TEST(SlabComparison, UniformSurfaceWeightsAlsoLeaveTheBottom)
{
  SlabOptions o;
  o.uniformSurfaceWeights = true;
  const auto results = slabComparison(o);
  const auto cotangent = slabComparison();
  for (int k = 0; k < 2; ++k) {
    EXPECT_LT(results[k].bottomLift, 1.0) << results[k].method;
    EXPECT_EQ(results[k].invertedTets, 0) << results[k].method;
    EXPECT_NE(results[k].maxTopNormalAngleDeg, cotangent[k].maxTopNormalAngleDeg); // other weights, other shape
  }
  EXPECT_DOUBLE_EQ(results[3].bottomLift, cotangent[3].bottomLift); // the volume methods do not change
}

TEST(VolumeLaplacianFilter, MatchesTheSolverAndReusesItsFactorisation)
{
  const TetMesh box = boxTetMesh({40, 10, 6}, {8, 2, 2});
  std::vector<int> ids;
  for (Eigen::Index i = 0; i < box.V.rows(); ++i)
    if (box.V(i, 0) < 1e-9 || box.V(i, 0) > 40 - 1e-9 || (std::abs(box.V(i, 0) - 20) < 1e-9 && box.V(i, 2) > 6 - 1e-9))
      ids.push_back(static_cast<int>(i));
  auto targetsFor = [&](double lift) {
    Eigen::MatrixX3d t(ids.size(), 3);
    for (std::size_t k = 0; k < ids.size(); ++k) {
      t.row(static_cast<Eigen::Index>(k)) = box.V.row(ids[k]);
      if (std::abs(box.V(ids[k], 0) - 20) < 1e-9)
        t(static_cast<Eigen::Index>(k), 2) += lift;
    }
    return t;
  };
  auto toPoints = [](const Eigen::MatrixX3d& t) {
    vtkNew<vtkPoints> p;
    for (Eigen::Index i = 0; i < t.rows(); ++i)
      p->InsertNextPoint(t(i, 0), t(i, 1), t(i, 2));
    return vtkSmartPointer<vtkPoints>(p.GetPointer());
  };
  const VolumeLaplacianDeformation solver(box, ids, LaplacianOrder::Bi);
  vtkNew<vtkTagMeshVolumeLaplacianFilter> f;
  f->SetInputData(toUnstructuredGrid(box));
  for (double lift : {2.0, 5.0, -3.0}) {
    f->SetConstraints(ids, toPoints(targetsFor(lift)));
    f->Update();
    const TetMesh out = toTetMesh(f->GetOutput(), "filter output");
    EXPECT_LE((out.V - solver.solve(targetsFor(lift))).cwiseAbs().maxCoeff(), 1e-9) << lift;
  }
  EXPECT_EQ(f->GetFactorizations(), 1); // three drags, one factorisation
  f->BiLaplacianOff();
  f->Update();
  EXPECT_EQ(f->GetFactorizations(), 2);
  // Mismatched counts: an error, no output.
  f->SetConstraints(ids, toPoints(targetsFor(1.0).topRows(3)));
  f->GlobalWarningDisplayOff(); // the error is expected; keep the log clean
  EXPECT_EQ(f->GetExecutive()->Update(), 0);
  f->GlobalWarningDisplayOn();
}

TEST(TetComponents, TheLargestFaceConnectedBodyIsKeptWithItsNodesOnly)
{
  // Two boxes of 3x2x2 and 1x1x1 cells side by side, 1 mm apart (no shared face): the larger
  // one is kept, node for node, and the smaller one's tetrahedra and nodes are gone.
  const TetMesh big = boxTetMesh({3, 2, 2}, {3, 2, 2}), small = boxTetMesh({1, 1, 1}, {1, 1, 1});
  TetMesh both;
  both.V.resize(small.V.rows() + big.V.rows(), 3);
  both.V.topRows(small.V.rows()) = small.V.rowwise() + Eigen::RowVector3d(4, 0, 0);
  both.V.bottomRows(big.V.rows()) = big.V;
  both.T.resize(small.T.rows() + big.T.rows(), 4);
  both.T.topRows(small.T.rows()) = small.T;
  both.T.bottomRows(big.T.rows()) = big.T.array() + static_cast<int>(small.V.rows());
  int dropped = -1;
  const TetMesh kept = largestTetComponent(both, &dropped);
  EXPECT_EQ(dropped, small.T.rows());
  ASSERT_EQ(kept.V.rows(), big.V.rows());
  ASSERT_EQ(kept.T.rows(), big.T.rows());
  EXPECT_EQ((kept.V - big.V).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((kept.T - big.T).cwiseAbs().maxCoeff(), 0);
  EXPECT_EQ(largestTetComponent(big).T.rows(), big.T.rows()); // one body: unchanged
}
