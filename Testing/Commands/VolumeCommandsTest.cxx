// `tagmesh slab-comparison` and `tagmesh deform-volume`: outputs, figures and refusals.
#include "tagmesh/deformation/BoxTetMesh.h"
#include "tagmesh/deformation/FemExport.h"
#include "tagmesh/deformation/TetMeshing.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace fs = std::filesystem;
using namespace tagmesh;

TEST(SlabComparisonCommand, WritesTheTableAndTheFourSlabs)
{
  const fs::path out = test::tempDir("slab-command");
  const auto r = test::runTagmesh("slab-comparison -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const CsvTable t = CsvTable::read(out / "slab_comparison.csv");
  ASSERT_EQ(t.rowCount(), 4u);
  EXPECT_EQ(t.text(3, t.column("method")), "volume bi");
  EXPECT_GT(t.number(3, t.column("bottom_lift_mm")), 5.0);
  for (const char* f : {"surface_single.vtu", "surface_bi.vtu", "volume_single.vtu", "volume_bi.vtu"})
    EXPECT_EQ(readTetMeshVtu(out / f).T.rows(), 11520) << f;
}

TEST(DeformVolumeCommand, MovesTheHandleKeepsTheFixedAndRefusesBadRegions)
{
  const fs::path dir = test::tempDir("deform-volume");
  fs::create_directories(dir);
  const TetMesh box = boxTetMesh({60, 20, 10}, {12, 4, 2});
  writeTetMeshVtu(box, dir / "box.vtu");
  const std::string base = "deform-volume --mesh " + (dir / "box.vtu").string() +
                           " --handle 25 5 9 35 15 11 --move 0 0 4 --fixed -1 -1 -1 0.5 21 11 --fixed 59.5 -1 -1 61 21 11";
  const auto r = test::runTagmesh(base + " -o " + (dir / "out").string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const TetMesh d = readTetMeshVtu(dir / "out/deformed.vtu");
  ASSERT_EQ(d.V.rows(), box.V.rows());
  for (Eigen::Index i = 0; i < box.V.rows(); ++i) {
    const Eigen::Vector3d p = box.V.row(i);
    if (p.x() < 0.5 || p.x() > 59.5)
      EXPECT_LE((d.V.row(i) - box.V.row(i)).norm(), 1e-9); // fixed
    if (std::abs(p.x() - 30) <= 5 && std::abs(p.y() - 10) <= 5 && p.z() > 9)
      EXPECT_NEAR(d.V(i, 2) - p.z(), 4.0, 1e-9); // handle
  }
  EXPECT_EQ(tetQuality(d).inverted, 0);
  std::ifstream js(dir / "out/deform_volume.json");
  EXPECT_EQ(nlohmann::json::parse(js)["inverted_tets"], 0);

  auto refuse = [&](const std::string& args, const std::string& fragment) {
    const auto b = test::runTagmesh(args + " -o " + (dir / "bad").string());
    EXPECT_EQ(b.exitCode, 2) << args;
    EXPECT_NE(b.err.find(fragment), std::string::npos) << b.err;
    EXPECT_FALSE(fs::exists(dir / "bad"));
  };
  refuse("deform-volume --mesh " + (dir / "box.vtu").string() + " --handle 100 100 100 101 101 101 --move 0 0 1",
         "--handle: selects no vertex");
  refuse("deform-volume --mesh " + (dir / "box.vtu").string() + " --handle 1 2 3 --move 0 0 1", "box (6 numbers)");
  refuse("deform-volume --mesh " + (dir / "missing.vtu").string() + " --handle 0 0 0 1 --move 0 0 1", "missing.vtu");
}
