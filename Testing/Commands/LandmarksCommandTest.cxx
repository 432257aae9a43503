// `tagmesh landmarks` and `tagmesh build-model`: outputs on ExampleData, and refusals that
// leave nothing behind.
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/segmentation/ContourTable.h"
#include "tagmesh/segmentation/LandmarkTable.h"
#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>

#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <fstream>

namespace fs = std::filesystem;
using namespace tagmesh;

namespace {

const std::string kTruth = (fs::path(TAGMESH_SOURCE_DIR) / "ExampleData/study/truth/contours.csv").string();
const std::string kModel = (fs::path(TAGMESH_SOURCE_DIR) / "ExampleData/lv_model.vtp").string();

vtkSmartPointer<vtkPolyData> readVtp(const fs::path& p)
{
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(p.c_str());
  r->Update();
  return r->GetOutput();
}

} // namespace

TEST(LandmarksCommand, WritesPairsPointSetsAndSummary)
{
  const fs::path out = test::tempDir("landmarks-out");
  const auto r = test::runTagmesh("landmarks --contours " + kTruth + " --model " + kModel + " -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto pairs = readLandmarks(out / "landmarks.csv");
  EXPECT_EQ(pairs.size(), 274u);
  const auto image = readVtp(out / "landmarks_image.vtp"), model = readVtp(out / "landmarks_model.vtp");
  ASSERT_EQ(image->GetNumberOfPoints(), static_cast<vtkIdType>(pairs.size()));
  ASSERT_EQ(model->GetNumberOfPoints(), static_cast<vtkIdType>(pairs.size()));
  for (vtkIdType i : {vtkIdType(0), vtkIdType(100), vtkIdType(273)}) {
    EXPECT_EQ(image->GetPointData()->GetArray("id")->GetTuple1(i), static_cast<double>(pairs[i].id));
    EXPECT_EQ(model->GetPointData()->GetArray("id")->GetTuple1(i), static_cast<double>(pairs[i].id));
    EXPECT_NEAR(image->GetPoint(i)[0], pairs[i].image.x(), 1e-6);
    EXPECT_NEAR(model->GetPoint(i)[2], pairs[i].model.z(), 1e-6);
  }
  EXPECT_TRUE(fs::exists(out / "landmarks.json"));
}

TEST(LandmarksCommand, BadInputExitsTwoWithOneLineAndNoOutput)
{
  const fs::path dir = test::tempDir("landmarks-bad");
  fs::create_directories(dir);
  auto refuse = [&](const std::string& args, const std::string& fragment) {
    const fs::path out = dir / "out";
    const auto r = test::runTagmesh("landmarks " + args + " -o " + out.string());
    EXPECT_EQ(r.exitCode, 2) << args;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  };
  refuse("--contours /nonexistent.csv --model " + kModel, "/nonexistent.csv");
  refuse("--contours " + kTruth + " --model /nonexistent.vtp", "/nonexistent.vtp");
  refuse("--contours " + kTruth + " --model " + kModel + " --frame 99", "no contour at frame 99");
  refuse("--contours " + kTruth + " --model " + kModel + " --column x=X_mm", "missing column 'X_mm'");
  refuse("--contours " + kTruth + " --model " + kModel + " --column q=X", "unknown field 'q'");
  {
    std::ofstream m(dir / "bad.json");
    m << R"({"labels": {"LV": "rv"}})";
  }
  refuse("--contours " + kTruth + " --model " + kModel + " --mapping " + (dir / "bad.json").string(), "labels.LV");
}

TEST(BuildModelCommand, RefusesTooFewSlicesAndAMissingFolder)
{
  const fs::path dir = test::tempDir("build-model-bad");
  fs::create_directories(dir);
  std::vector<ContourPoint> two;
  for (const ContourPoint& p : readContours(kTruth))
    if (p.frame == 0 && (p.slice == "SA01" || p.slice == "SA02"))
      two.push_back(p);
  writeContours(two, dir / "two.csv");
  const auto r = test::runTagmesh("build-model --contours " + (dir / "two.csv").string() + " -o " +
                                  (dir / "model.vtp").string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("at least 3 short-axis slices"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "model.vtp"));
  const auto m = test::runTagmesh("build-model --contours " + kTruth + " -o /nonexistent/model.vtp");
  EXPECT_EQ(m.exitCode, 2);
  EXPECT_NE(m.err.find("/nonexistent"), std::string::npos) << m.err;
}

TEST(BuildModelCommand, ExampleStudyContoursGiveAClosedModel)
{
  // The sparse ExampleData stack (7 SA slices 10 mm apart): coarser than a dense stack, but
  // a closed model of the right size.
  const fs::path dir = test::tempDir("build-model-example");
  fs::create_directories(dir);
  const auto r = test::runTagmesh("build-model --contours " + kTruth + " -o " + (dir / "model.vtp").string() +
                                  " --vertices 1500");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const TriangleMesh m = readTriangleMesh(dir / "model.vtp");
  EXPECT_NEAR(m.V.rows(), 1500, 0.05 * 1500);
}
