// `build-model`'s steps on a dense phantom stack (20 short-axis slices 4.2 mm apart plus the
// two long-axis slices): the surface from the true contours, remeshed, against the subject's
// true surface.
#include "tagmesh/deformation/IsotropicRemeshing.h"
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/MeshMeasures.h"
#include "tagmesh/deformation/SurfaceDistance.h"
#include "tagmesh/deformation/TriangleQuality.h"
#include "tagmesh/landmarks/ContourStackSurface.h"
#include "tagmesh/phantom/PhantomStudy.h"
#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>

namespace fs = std::filesystem;
using namespace tagmesh;

TEST(BuildModel, DenseStackGivesAClosedAccurateWellShapedModel)
{
  const fs::path dir = test::tempDir("dense-stack");
  phantom::PhantomOptions o;
  o.saSlices = 20;
  o.sliceGap = 4.2;
  o.frames = 1;
  phantom::writePhantomStudy(o, dir);
  const auto slices = groupSliceContours(readContours(dir / "truth/contours.csv"), 0);
  TriangleMesh surface;
  contourStackSurface(slices, {}, surface.V, surface.F);
  EXPECT_TRUE(meshTopology(surface).closedManifold());
  const TriangleMesh model = isotropicRemesh(surface); // about 2800 vertices
  const MeshTopology topo = meshTopology(model);
  EXPECT_TRUE(topo.closedManifold());
  EXPECT_EQ(topo.components, 1);
  EXPECT_EQ(topo.eulerCharacteristic, 2); // genus 0
  EXPECT_NEAR(model.V.rows(), 2800, 0.05 * 2800);
  const TriangleMesh truth = readTriangleMesh(dir / "truth/surface_f00.vtp");
  EXPECT_LE(surfaceDistance(model, truth).mean, 0.5);
  EXPECT_LE(surfaceDistance(truth, model).mean, 0.5);
  EXPECT_GE(qualityStats(radiusRatios(model)).mean, 0.9);
  EXPECT_NEAR(enclosedVolume(model), enclosedVolume(truth), 0.02 * enclosedVolume(truth));
}

TEST(BuildModel, TooFewSlicesAreRefused)
{
  const auto all = readContours(fs::path(TAGMESH_SOURCE_DIR) / "ExampleData/study/truth/contours.csv");
  std::vector<ContourPoint> two;
  for (const ContourPoint& p : all)
    if (p.frame == 0 && (p.slice == "SA01" || p.slice == "SA02"))
      two.push_back(p);
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;
  EXPECT_NE(test::errorOf([&] { contourStackSurface(groupSliceContours(two, 0), {}, V, F); }).find("at least 3"),
            std::string::npos);
}
