// ExampleData's generic model: what the generator produces, and the kind of mesh it claims.
#include "tagmesh/test/TestSupport.h"

#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/MeshMeasures.h"
#include "tagmesh/phantom/GenericModel.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

using namespace tagmesh;

TEST(ExampleData, GenericModelIsAClosedSegmentationLikeShellOfAbout2800Vertices)
{
  const TriangleMesh m = readTriangleMesh(test::exampleData() / "lv_model.vtp");
  EXPECT_GT(m.V.rows(), 2700);
  EXPECT_LT(m.V.rows(), 2900);
  const MeshTopology t = meshTopology(m);
  EXPECT_TRUE(t.closedManifold());
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.eulerCharacteristic, 2);
  // Encloses the generic myocardium (analytic volume) to within 3 % (voxelised at 1 mm).
  const phantom::LVShape shape;
  EXPECT_NEAR(enclosedVolume(m) / shape.myocardialVolume(), 1.0, 0.03);
  // Irregular like a segmentation-derived mesh: some thin triangles (radius ratio 2r/R < 0.5).
  int thin = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm();
    const double area = 0.5 * (b - a).cross(c - a).norm();
    const double s = 0.5 * (la + lb + lc);
    const double ratio = 2 * (area / s) / (la * lb * lc / (4 * area));
    thin += ratio < 0.5;
  }
  EXPECT_GT(thin, 10);
}

TEST(ExampleData, GenericModelIsWhatTheGeneratorProduces)
{
  const TriangleMesh stored = readTriangleMesh(test::exampleData() / "lv_model.vtp");
  const TriangleMesh made = phantom::makeGenericModel(phantom::LVShape{}, 2800);
  ASSERT_EQ(stored.V.rows(), made.V.rows());
  ASSERT_EQ(stored.F.rows(), made.F.rows());
  EXPECT_LT((stored.V - made.V).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_TRUE(stored.F == made.F);
}

TEST(SharedData, OriginalGenericModelIsAcceptedAsAMesh)
{
  const std::filesystem::path p = std::filesystem::path(TAGMESH_SHARED_DATA_DIR) / "LV_boundary.vtk";
  if (!std::filesystem::exists(p))
    GTEST_SKIP() << p << " absent (../shared/data is only in the developers' and CI checkouts)";
  const TriangleMesh m = readTriangleMesh(p);
  EXPECT_EQ(m.V.rows(), 2833);
  EXPECT_EQ(m.F.rows(), 5662);
  EXPECT_TRUE(meshTopology(m).closedManifold());
}
