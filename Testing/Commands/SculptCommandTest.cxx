// `tagmesh sculpt`: a plane under a polygon (weight 0 -> still, weight 1 -> exactly D), the
// blur comparison on the face scan fran_cut.vtk, and refusals that leave no output.
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <fstream>
#include <map>

namespace fs = std::filesystem;
using namespace tagmesh;

namespace {

// A 61 x 61 grid over [-50, 50]^2 mm at z = 0.
TriangleMesh plane()
{
  const int n = 61;
  TriangleMesh m;
  m.V.resize(n * n, 3);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      m.V.row(j * n + i) << -50 + 100.0 * i / (n - 1), -50 + 100.0 * j / (n - 1), 0;
  m.F.resize(2 * (n - 1) * (n - 1), 3);
  int f = 0;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      m.F.row(f++) << j * n + i, j * n + i + 1, (j + 1) * n + i + 1;
      m.F.row(f++) << j * n + i, (j + 1) * n + i + 1, (j + 1) * n + i;
    }
  return m;
}

// The camera of fran_cut's VTK example: the face seen from the front.
const std::string kFranCamera = " --camera-position 0.327637 -0.116299 -0.256418 --focal-point 0.052665 -0.129454 "
                                "-0.0573973 --view-up -0.0225386 0.999137 0.034901 --window 300 300";
const std::string kCheek = " --polygon 62 150 112 142 122 195 80 210";

} // namespace

TEST(SculptCommand, PlaneMovesByWeightTimesD)
{
  const fs::path dir = test::tempDir("sculpt-plane");
  fs::create_directories(dir);
  const TriangleMesh p = plane();
  writeTriangleMesh(p, dir / "plane.vtp");
  const std::string args = "sculpt --mesh " + (dir / "plane.vtp").string() +
                           " --camera-position 0 0 300 --focal-point 0 0 0 --view-up 0 1 0 --window 400 400"
                           " --polygon 120 120 280 120 280 280 120 280 --blur mean --iterations 3 --move 1 2 8 -o " +
                           (dir / "out").string();
  const auto r = test::runTagmesh(args);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* f : {"sculpted.vtp", "mask.png", "weights.png", "sculpt.json"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  auto poly = readPolyData(dir / "out/sculpted.vtp");
  vtkDataArray* w = poly->GetPointData()->GetArray("weight");
  ASSERT_NE(w, nullptr);
  const TriangleMesh s = toTriangleMesh(poly, "sculpted");
  int zero = 0, one = 0;
  for (Eigen::Index i = 0; i < p.V.rows(); ++i) {
    const Eigen::RowVector3d d = s.V.row(i) - p.V.row(i);
    const double wi = w->GetTuple1(i);
    EXPECT_LE((d - wi * Eigen::RowVector3d(1, 2, 8)).norm(), 1e-5); // .vtp stores what it was given
    zero += wi == 0;
    one += wi == 1;
    if (std::abs(p.V(i, 0)) > 45 || std::abs(p.V(i, 1)) > 45)
      EXPECT_EQ(wi, 0); // far outside the polygon's +-28 mm square plus the blur
    if (std::abs(p.V(i, 0)) < 15 && std::abs(p.V(i, 1)) < 15)
      EXPECT_EQ(wi, 1);
  }
  EXPECT_GT(zero, 1000);
  EXPECT_GT(one, 100);
  std::ifstream js(dir / "out/sculpt.json");
  const auto j = nlohmann::json::parse(js);
  EXPECT_NEAR(j["result"]["max_displacement"].get<double>(), std::sqrt(69.0), 1e-9);
}

TEST(SculptCommand, BlurComparisonOnTheFaceScan)
{
  const fs::path face = fs::path(TAGMESH_SHARED_DATA_DIR) / "fran_cut.vtk";
  if (!fs::exists(face))
    GTEST_SKIP() << face << " is absent (../shared/data is not part of a user's clone)";
  const fs::path out = test::tempDir("sculpt-cheek");
  // D = 6 mm towards the camera (the scan is in metres).
  const auto r = test::runTagmesh("sculpt --mesh " + face.string() + kFranCamera + kCheek +
                                  " --move 0.0048568 0.00023236 -0.0035153 --compare-blurs -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const CsvTable t = CsvTable::read(out / "blur_comparison.csv");
  ASSERT_EQ(t.rowCount(), 6u);
  std::map<std::string, double> reached, slope, moved;
  for (std::size_t i = 0; i < t.rowCount(); ++i) {
    const std::string key = t.text(i, t.column("blur")) + "/" + t.text(i, t.column("iterations"));
    reached[key] = t.number(i, t.column("reached_fraction"));
    slope[key] = t.number(i, t.column("max_gradient"));
    moved[key] = t.number(i, t.column("moved_vertices"));
    EXPECT_LE(reached[key], 1.0 + 1e-9) << key; // never beyond D
    EXPECT_GT(t.number(i, t.column("moved_vertices")), 10) << key;
  }
  // The median keeps the binary mask: full D inside and the steepest edge; repeated, it
  // erodes a small region (fewer vertices move).
  EXPECT_NEAR(reached["median/20"], 1.0, 1e-6);
  EXPECT_LT(moved["median/40"], moved["median/20"]);
  EXPECT_LT(moved["median/20"], moved["gaussian/20"]);
  for (const char* k : {"mean/20", "gaussian/20", "mean/40", "gaussian/40"})
    EXPECT_LT(slope[k], slope["median/20"]) << k;
  // More passes: smoother and less of D reached, for the mean and the Gaussian.
  for (const char* b : {"mean", "gaussian"}) {
    EXPECT_LT(reached[std::string(b) + "/40"], reached[std::string(b) + "/20"]) << b;
    EXPECT_LT(slope[std::string(b) + "/40"], slope[std::string(b) + "/20"]) << b;
  }
  // The Gaussian kernel is narrower than the box of the same size: it keeps more of D.
  EXPECT_GT(reached["gaussian/20"], reached["mean/20"]);
}

TEST(SculptCommand, RefusesBadInputAndLeavesNoOutput)
{
  const fs::path dir = test::tempDir("sculpt-bad");
  fs::create_directories(dir);
  writeTriangleMesh(plane(), dir / "plane.vtp");
  const std::string mesh = " --mesh " + (dir / "plane.vtp").string();
  const std::string cam = " --camera-position 0 0 300 --focal-point 0 0 0 --view-up 0 1 0 --window 400 400";
  const std::string square = " --polygon 120 120 280 120 280 280 120 280";
  auto refuse = [&](const std::string& args, const std::string& fragment) {
    const auto b = test::runTagmesh("sculpt" + args + " -o " + (dir / "bad").string());
    EXPECT_EQ(b.exitCode, 2) << args;
    EXPECT_NE(b.err.find(fragment), std::string::npos) << args << ": " << b.err;
    EXPECT_FALSE(fs::exists(dir / "bad")) << args;
  };
  refuse(mesh + cam + " --move 0 0 1", "--polygon or --mask");
  refuse(mesh + cam + square, "--move or --along-normal");
  refuse(mesh + cam + " --polygon 1 2 3 4 5 --move 0 0 1", "--polygon: 5 numbers");
  refuse(mesh + cam + square + " --move 0 0 1 --along-normal 2", "excludes");
  refuse(mesh + cam + square + " --move 0 0 1 --kernel 12", "--kernel: 12 is even");
  refuse(mesh + cam + square + " --move 0 0 1 --blur box", "--blur");
  refuse(mesh + " --camera-position 0 0 0 --focal-point 0 0 0" + square + " --move 0 0 1", "coincide");
  refuse(mesh + " --camera-position 0 0 300 --view-up 0 0 1" + square + " --move 0 0 1", "view up");
  refuse(mesh + " --camera-position 0 0 -300 --view-up 0 1 0 --window 400 400 --polygon 1000 1000 1100 1000 1100 1100 "
                "--move 0 0 1",
         "covers no vertex");
  refuse(" --mesh " + (dir / "none.vtp").string() + cam + square + " --move 0 0 1", "none.vtp");
  refuse(mesh + cam + " --mask " + (dir / "none.png").string() + " --move 0 0 1", "none.png");
  refuse(mesh + cam + " --mask " + (dir / "plane.vtp").string() + " --move 0 0 1", "not an image");
  refuse(mesh + cam + square + " --move 0 0 nan", "--move");
}
