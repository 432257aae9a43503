// `tagmesh deform` and `tagmesh quality`: a fit from a landmarks.csv written here, and the
// refusals a user meets (missing files, landmarks off the model, too few, bad options).
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/SurfaceDistance.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/LandmarkTable.h"
#include "tagmesh/test/LandmarkCase.h"
#include "tagmesh/test/Shapes.h"
#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>

#include <fstream>

namespace fs = std::filesystem;
using namespace tagmesh;

namespace {

struct Files {
  fs::path dir, model, landmarks;
  test::LandmarkCase c;
};

Files makeFiles(const std::string& name, bool withTriangles)
{
  Files f;
  f.dir = test::tempDir(name);
  fs::create_directories(f.dir);
  const TriangleMesh model = test::icosphere(3, 30.0);
  f.model = f.dir / "model.vtp";
  writeTriangleMesh(model, f.model);
  f.c = test::makeLandmarkCase(model, 60, 5, 1.0, 10.0, 1.05);
  const Eigen::MatrixX3d P = surfacePointPositions(f.c.modelLandmarks, model);
  std::vector<LandmarkPair> pairs;
  for (Eigen::Index k = 0; k < P.rows(); ++k) {
    LandmarkPair p;
    p.id = k;
    p.model = P.row(k).transpose();
    p.image = f.c.imageLandmarks.row(k).transpose();
    if (withTriangles) {
      p.triangle = f.c.modelLandmarks[k].triangle;
      p.u = f.c.modelLandmarks[k].u;
      p.v = f.c.modelLandmarks[k].v;
    }
    pairs.push_back(p);
  }
  f.landmarks = f.dir / "landmarks.csv";
  writeLandmarks(pairs, f.landmarks);
  return f;
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

} // namespace

TEST(DeformCommand, FitsAndWritesEveryStage)
{
  for (bool tri : {true, false}) {
    const Files f = makeFiles(tri ? "deform-bary" : "deform-closest", tri);
    const fs::path out = f.dir / "fit";
    const auto r = test::runTagmesh("deform --model " + f.model.string() + " --landmarks " + f.landmarks.string() +
                                    " -o " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* name : {"pass1.vtp", "global.vtp", "lsd.vtp", "fitted.vtp", "deform.json"})
      EXPECT_TRUE(fs::exists(out / name)) << name;
    const TriangleMesh fitted = readTriangleMesh(out / "fitted.vtp");
    EXPECT_LT(surfaceDistance(fitted, f.c.truth).mean, 0.05);
  }
}

TEST(DeformCommand, TpsBaselineAndQualityReport)
{
  const Files f = makeFiles("deform-tps", true);
  const fs::path out = f.dir / "tps";
  ASSERT_EQ(test::runTagmesh("deform --method tps --model " + f.model.string() + " --landmarks " +
                             f.landmarks.string() + " -o " + out.string())
                .exitCode,
            0);
  EXPECT_TRUE(fs::exists(out / "tps.vtp"));
  const fs::path prefix = f.dir / "q";
  const auto r = test::runTagmesh("quality " + (out / "fitted.vtp").string() + " -o " + prefix.string() + " --bins 10");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const CsvTable t = CsvTable::read(prefix.string() + ".csv");
  EXPECT_EQ(t.rowCount(), 10u);
  long total = 0;
  for (std::size_t k = 0; k < t.rowCount(); ++k)
    total += t.integer(k, 2);
  EXPECT_EQ(total, readTriangleMesh(out / "fitted.vtp").F.rows());
  EXPECT_GT(fs::file_size(prefix.string() + ".png"), 1000u);
}

TEST(DeformCommand, BadInputIsRefusedWithOneLineAndNoOutput)
{
  const Files f = makeFiles("deform-bad", false);
  const fs::path out = f.dir / "out";
  // Landmarks off the model, too few landmarks, a broken table.
  const fs::path far = f.dir / "far.csv", few = f.dir / "few.csv", broken = f.dir / "broken.csv";
  std::ofstream(far) << "id,model_x,model_y,model_z,image_x,image_y,image_z\n0,100,0,0,1,2,3\n";
  std::ofstream(few) << "id,model_x,model_y,model_z,image_x,image_y,image_z\n0,30,0,0,31,0,0\n1,0,30,0,0,31,0\n";
  std::ofstream(broken) << "id,model_x,model_y\n0,1,2\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--model " + (f.dir / "none.vtp").string() + " --landmarks " + f.landmarks.string(), "no such mesh file"},
      {"--model " + f.model.string() + " --landmarks " + (f.dir / "none.csv").string(), "no such table"},
      {"--model " + f.model.string() + " --landmarks " + far.string(), "from the model surface"},
      {"--model " + f.model.string() + " --landmarks " + few.string(), "at least 3"},
      {"--model " + f.model.string() + " --landmarks " + broken.string(), "missing column"},
      {"--model " + f.model.string() + " --landmarks " + f.landmarks.string() + " --method spline", "method"},
      {"--model " + f.model.string() + " --landmarks " + f.landmarks.string() + " --landmark-weight -1", "weight"},
  };
  for (const auto& [args, expected] : cases) {
    const auto r = test::runTagmesh("deform " + args + " -o " + out.string());
    EXPECT_EQ(r.exitCode, 2) << args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  const auto q = test::runTagmesh("quality " + (f.dir / "none.vtp").string());
  EXPECT_EQ(q.exitCode, 2);
  EXPECT_EQ(lines(q.err), 1) << q.err;
}
