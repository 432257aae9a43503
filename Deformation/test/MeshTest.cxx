// Mesh IO by extension and mesh measures against analytic shapes.
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/MeshMeasures.h"
#include "tagmesh/segmentation/Error.h"

#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace fs = std::filesystem;
using namespace tagmesh;
using tagmesh::test::errorOf;

namespace {

TriangleMesh octahedron(double r)
{
  TriangleMesh m;
  m.V.resize(6, 3);
  m.V << r, 0, 0, -r, 0, 0, 0, r, 0, 0, -r, 0, 0, 0, r, 0, 0, -r;
  m.F.resize(8, 3);
  m.F << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
  return m;
}

} // namespace

TEST(MeshMeasures, OctahedronVolumeAreaAndTopology)
{
  const TriangleMesh m = octahedron(2.0);
  EXPECT_NEAR(enclosedVolume(m), 4.0 / 3.0 * 8.0, 1e-12); // (4/3) r^3
  EXPECT_NEAR(surfaceArea(m), 8 * std::sqrt(3.0) / 4 * 8.0, 1e-12); // 8 equilateral, edge r sqrt 2
  const MeshTopology t = meshTopology(m);
  EXPECT_TRUE(t.closedManifold());
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.eulerCharacteristic, 2);
}

TEST(MeshMeasures, DetectsHolesFlipsAndExtraComponents)
{
  TriangleMesh open = octahedron(1);
  open.F.conservativeResize(7, 3);
  EXPECT_EQ(meshTopology(open).boundaryEdges, 3);
  TriangleMesh flipped = octahedron(1);
  std::swap(flipped.F(0, 1), flipped.F(0, 2));
  EXPECT_EQ(meshTopology(flipped).inconsistentEdges, 3);
  TriangleMesh two = octahedron(1);
  const TriangleMesh b = octahedron(1);
  two.V.conservativeResize(12, 3);
  two.V.bottomRows(6) = b.V.array() + 5.0;
  two.F.conservativeResize(16, 3);
  two.F.bottomRows(8) = b.F.array() + 6;
  EXPECT_EQ(meshTopology(two).components, 2);
}

TEST(MeshIO, EveryFormatRoundTrips)
{
  const TriangleMesh m = octahedron(3.0);
  for (const char* ext : {".vtp", ".vtk", ".stl", ".obj", ".ply"}) {
    const fs::path p = fs::temp_directory_path() / (std::string("tagmesh-octa") + ext);
    writeTriangleMesh(m, p);
    const TriangleMesh back = readTriangleMesh(p);
    EXPECT_NEAR(enclosedVolume(back), enclosedVolume(m), 1e-4) << ext;
    EXPECT_EQ(back.F.rows(), m.F.rows()) << ext;
  }
}

TEST(MeshIO, BadFilesGiveClearErrors)
{
  const fs::path dir = fs::temp_directory_path();
  EXPECT_NE(errorOf([&] { readTriangleMesh(dir / "tagmesh-none.vtp"); }).find("no such mesh file"), std::string::npos);
  const fs::path empty = dir / "tagmesh-empty.vtp";
  std::ofstream(empty).close();
  EXPECT_NE(errorOf([&] { readTriangleMesh(empty); }).find("empty mesh file"), std::string::npos);
  const fs::path junk = dir / "tagmesh-junk.vtp";
  std::ofstream(junk) << "this is not xml";
  EXPECT_NE(errorOf([&] { readTriangleMesh(junk); }).find(junk.string()), std::string::npos);
  const fs::path ext = dir / "tagmesh-mesh.xyz";
  std::ofstream(ext) << "1 2 3";
  EXPECT_NE(errorOf([&] { readTriangleMesh(ext); }).find("unknown mesh extension"), std::string::npos);
  EXPECT_NE(errorOf([&] { readTriangleMesh(dir); }).find("not a regular file"), std::string::npos);
}
