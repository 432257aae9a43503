// `tagmesh segment`: outputs on the example study, and refusals that leave nothing behind.
#include "tagmesh/segmentation/ContourTable.h"
#include "tagmesh/segmentation/MarkerTable.h"
#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>

#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

namespace fs = std::filesystem;
using namespace tagmesh;

TEST(SegmentCommand, WritesTablesPointSetAndPictures)
{
  const fs::path out = test::tempDir("segment-out");
  const auto r = test::runTagmesh("segment " + (fs::path(TAGMESH_SOURCE_DIR) / "ExampleData/study").string() +
                                  " -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto contours = readContours(out / "contours.csv");
  const auto markers = readMarkers(out / "markers.csv");
  EXPECT_GT(contours.size(), 10000u);
  EXPECT_GT(markers.size(), 5000u);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((out / "markers.vtp").c_str());
  reader->Update();
  ASSERT_EQ(reader->GetOutput()->GetNumberOfPoints(), static_cast<vtkIdType>(markers.size()));
  EXPECT_NEAR(reader->GetOutput()->GetPoint(0)[0], markers[0].x.x(), 1e-4); // markers.csv keeps 4 decimals
  EXPECT_EQ(reader->GetOutput()->GetPointData()->GetArray("id")->GetTuple1(0), static_cast<double>(markers[0].id));
  EXPECT_TRUE(fs::exists(out / "slices/SA04_f00.png"));
  EXPECT_TRUE(fs::exists(out / "slices/SA04_f07.png"));
  EXPECT_TRUE(fs::exists(out / "segmentation.json"));
}

TEST(SegmentCommand, BadStudyExitsTwoWithOneLineAndNoOutput)
{
  const fs::path out = test::tempDir("segment-bad");
  const auto r = test::runTagmesh("segment /nonexistent/study -o " + out.string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("/nonexistent/study"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(SegmentCommand, InitialContoursOfAnUnknownSliceAreRefusedWithNoOutput)
{
  const fs::path dir = test::tempDir("segment-init");
  fs::create_directories(dir);
  ContourPoint p;
  p.slice = "SA42";
  p.label = "endo";
  writeContours({p, p, p}, dir / "init.csv");
  const fs::path out = dir / "out";
  const auto r = test::runTagmesh("segment " + (fs::path(TAGMESH_SOURCE_DIR) / "ExampleData/study").string() +
                                  " --no-markers --init-contours " + (dir / "init.csv").string() + " -o " + out.string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("SA42"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
  const auto missing = test::runTagmesh("segment " + (fs::path(TAGMESH_SOURCE_DIR) / "ExampleData/study").string() +
                                        " --init-contours " + (dir / "absent.csv").string() + " -o " + out.string());
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("absent.csv"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(out));
}
