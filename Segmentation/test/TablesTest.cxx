// Stage tables, manifest and atomic outputs: round trips and the errors users see.
#include "tagmesh/segmentation/ContourTable.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/LandmarkTable.h"
#include "tagmesh/segmentation/MarkerTable.h"
#include "tagmesh/segmentation/OutputStage.h"
#include "tagmesh/segmentation/SliceGeometry.h"
#include "tagmesh/segmentation/StudyManifest.h"

#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>

#include <fstream>

namespace fs = std::filesystem;
using namespace tagmesh;
using tagmesh::test::errorOf;

namespace {

fs::path temp(const std::string& name)
{
  const fs::path p = fs::temp_directory_path() / ("tagmesh-seg-" + name);
  fs::remove_all(p);
  return p;
}

} // namespace

TEST(CsvTable, AcceptsAnyColumnOrderExtraColumnsAndTabs)
{
  const fs::path p = temp("order.tsv");
  std::ofstream(p) << "z\tnote\tx\ty\tlabel\tindex\tframe\tslice\n3\thello\t1\t2\tendo\t0\t4\tSA01\n";
  const auto pts = readContours(p);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_EQ(pts[0].x, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(pts[0].frame, 4);
  EXPECT_FALSE(pts[0].hasPixel());
}

TEST(CsvTable, ErrorsNameFileRowAndColumn)
{
  const fs::path p = temp("bad.csv");
  std::ofstream(p) << "slice,frame,label,index,x,y,z\nSA01,0,endo,0,1.0,nan,3\n";
  const std::string e = errorOf([&] { readContours(p); });
  EXPECT_NE(e.find(p.string()), std::string::npos) << e;
  EXPECT_NE(e.find("column 'y'"), std::string::npos) << e;
  std::ofstream(p) << "slice,frame,label,index,x,y\nSA01,0,endo,0,1,2\n";
  EXPECT_NE(errorOf([&] { readContours(p); }).find("missing column 'z'"), std::string::npos);
  std::ofstream(p) << "slice,frame,label,index,x,y,z\nSA01,0,myo,0,1,2,3\n";
  EXPECT_NE(errorOf([&] { readContours(p); }).find("expected endo or epi"), std::string::npos);
  std::ofstream(p) << "slice,frame,label,index,x,y,z\nSA01,0,endo,0,1,2\n";
  EXPECT_NE(errorOf([&] { readContours(p); }).find("expected 7 columns"), std::string::npos);
  // A frame beyond int's range is refused, not wrapped to another frame (2^32 would read as 0).
  std::ofstream(p) << "slice,frame,label,index,x,y,z\nSA01,4294967296,endo,0,1,2,3\n";
  EXPECT_NE(errorOf([&] { readContours(p); }).find("column 'frame': 4294967296 is out of range"), std::string::npos);
  EXPECT_NE(errorOf([&] { readContours(temp("missing.csv")); }).find("no such table"), std::string::npos);
  std::ofstream(p) << "";
  EXPECT_NE(errorOf([&] { readContours(p); }).find("empty table"), std::string::npos);
}

TEST(MarkerTable, RoundTripKeepsEveryField)
{
  MarkerPoint m;
  m.id = 10507;
  m.slice = "SA02";
  m.frame = 3;
  m.i = -2;
  m.j = 5;
  m.kind = "grid";
  m.x = {-12.3456, 7.5, 100.0001};
  m.u = 12.5;
  m.v = 99.25;
  const fs::path p = temp("markers.csv");
  writeMarkers({m}, p);
  const auto back = readMarkers(p);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].id, m.id);
  EXPECT_EQ(back[0].i, m.i);
  EXPECT_EQ(back[0].j, m.j);
  EXPECT_EQ(back[0].kind, "grid");
  EXPECT_LT((back[0].x - m.x).norm(), 1e-4);
  EXPECT_NEAR(back[0].v, 99.25, 1e-9);
}

TEST(ContourTable, WeightsRoundTripAndOnlyWhenGiven)
{
  ContourPoint a, b;
  a.slice = b.slice = "SA01";
  a.label = b.label = "endo";
  b.index = 1;
  const fs::path plain = temp("contours-plain.csv"), weighted = temp("contours-weighted.csv");
  writeContours({a, b}, plain);
  std::ifstream in(plain);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.find("weight"), std::string::npos); // tables without weights stay as they were
  b.weight = 0.25;
  writeContours({a, b}, weighted);
  const auto back = readContours(weighted);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].weight, 1.0);
  EXPECT_EQ(back[1].weight, 0.25);
  EXPECT_EQ(readContours(plain)[1].weight, 1.0);
  // A weight that is not positive is refused, naming the column.
  std::ofstream(weighted) << "slice,frame,label,index,x,y,z,weight\nSA01,0,endo,0,1,2,3,-1\n";
  EXPECT_NE(errorOf([&] { readContours(weighted); }).find("'weight'"), std::string::npos);
}

TEST(LandmarkTable, WeightsRoundTrip)
{
  LandmarkPair p;
  p.id = 7;
  p.weight = 0.5;
  const fs::path f = temp("landmarks-weight.csv");
  writeLandmarks({p}, f);
  EXPECT_EQ(readLandmarks(f)[0].weight, 0.5);
  std::ofstream(f) << "id,model_x,model_y,model_z,image_x,image_y,image_z\n1,0,0,0,1,1,1\n";
  EXPECT_EQ(readLandmarks(f)[0].weight, 1.0); // tables of other tools: weight 1
}

TEST(StudyManifest, RoundTripAndFieldErrors)
{
  const fs::path dir = temp("study");
  fs::create_directories(dir / "nifti");
  std::ofstream(dir / "nifti/SA01.nii.gz") << "x";
  StudyManifest s;
  s.rrInterval = 800;
  StudySlice sl;
  sl.name = "SA01";
  sl.file = "nifti/SA01.nii.gz";
  sl.frames = 2;
  sl.triggerTimes = {0, 40};
  sl.tagSpacing = 7;
  sl.tagAngles = {45, 135};
  s.slices.push_back(sl);
  s.generator["seed"] = "3";
  writeStudyManifest(s, dir / "study.json");
  const StudyManifest back = readStudyManifest(dir);
  ASSERT_EQ(back.slices.size(), 1u);
  EXPECT_EQ(back.slices[0].tagAngles, sl.tagAngles);
  EXPECT_EQ(back.generator.at("seed"), "3");
  // A manifest naming a missing file names the slice and the file.
  std::ofstream(dir / "study.json") << R"({"slices":[{"name":"SA01","role":"SA","file":"nifti/none.nii"}]})";
  const std::string e = errorOf([&] { readStudyManifest(dir); });
  EXPECT_NE(e.find("slices[0]"), std::string::npos) << e;
  EXPECT_NE(e.find("none.nii"), std::string::npos) << e;
  std::ofstream(dir / "study.json") << R"({"slices":[{"name":"SA01","role":"XX","file":"nifti/SA01.nii.gz"}]})";
  EXPECT_NE(errorOf([&] { readStudyManifest(dir); }).find("role must be"), std::string::npos);
  // Frame numbers must be whole numbers within int's range (a fuzzer found 1e300 reaching an
  // undefined double-to-int conversion).
  for (const char* bad : {R"("frames":1e300)", R"("frames":2.5)", R"("frames":"2")"}) {
    std::ofstream(dir / "study.json")
        << R"({"slices":[{"name":"SA01","role":"SA","file":"nifti/SA01.nii.gz",)" << bad << "}]}";
    const std::string f = errorOf([&] { readStudyManifest(dir); });
    EXPECT_NE(f.find("\"frames\""), std::string::npos) << bad << ": " << f;
  }
  std::ofstream(dir / "study.json")
      << R"({"end_diastolic_frame":-1e30,"slices":[{"name":"SA01","role":"SA","file":"nifti/SA01.nii.gz"}]})";
  EXPECT_NE(errorOf([&] { readStudyManifest(dir); }).find("must be a whole number"), std::string::npos);
  std::ofstream(dir / "study.json")
      << R"({"end_diastolic_frame":3.0,"slices":[{"name":"SA01","role":"SA","file":"nifti/SA01.nii.gz","frames":4}]})";
  EXPECT_EQ(readStudyManifest(dir).endDiastolicFrame, 3);
  EXPECT_EQ(readStudyManifest(dir).slices[0].frames, 4);
  std::ofstream(dir / "study.json") << "{ not json";
  EXPECT_NE(errorOf([&] { readStudyManifest(dir); }).find("not valid JSON"), std::string::npos);
}

TEST(StudyManifest, ImagePathsStayInsideTheStudyFolder)
{
  const fs::path dir = temp("study-paths");
  fs::create_directories(dir / "nifti");
  std::ofstream(dir / "nifti/SA01.nii.gz") << "x";
  const auto manifest = [&](const std::string& image) {
    std::ofstream(dir / "study.json") << R"({"slices":[{"name":"SA01","role":"SA",)" << image << "}]}";
  };
  // Refused before anything outside is looked at, naming the field, the path and why.
  struct Bad {
    const char* key;
    const char* path;
    const char* why;
  };
  for (const Bad& bad : {Bad{"file", "../../../../etc/passwd", "leads outside"}, Bad{"dicom", "dicom/../../etc", "leads outside"},
                         Bad{"file", "nifti/./../../x.nii", "leads outside"}, Bad{"file", "/etc/passwd", "absolute path"},
                         Bad{"dicom", "/tmp", "absolute path"}}) {
    manifest(std::string("\"") + bad.key + "\":\"" + bad.path + "\"");
    const std::string e = errorOf([&] { readStudyManifest(dir); });
    EXPECT_NE(e.find("slices[0]: field \"" + std::string(bad.key) + "\""), std::string::npos) << e;
    EXPECT_NE(e.find(std::string("\"") + bad.path + "\""), std::string::npos) << e;
    EXPECT_NE(e.find(bad.why), std::string::npos) << e;
  }
  // Down and back up again stays inside.
  manifest(R"("file":"nifti/../nifti/./SA01.nii.gz")");
  EXPECT_EQ(readStudyManifest(dir).slices.at(0).file, "nifti/../nifti/./SA01.nii.gz");
}

TEST(OutputStage, NothingAppearsUnlessCommitted)
{
  const fs::path out = temp("stage-out");
  {
    OutputStage stage(out);
    std::ofstream(stage.path("a/b.txt")) << "partial";
  } // destroyed without commit, as when a run throws
  EXPECT_FALSE(fs::exists(out));
  {
    OutputStage stage(out);
    std::ofstream(stage.path("a/b.txt")) << "done";
    stage.commit();
  }
  EXPECT_TRUE(fs::exists(out / "a/b.txt"));
  int entries = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 1); // no staging folder left behind
}

TEST(SliceGeometry, PixelAndPatientCoordinatesAreInverse)
{
  SliceGeometry g;
  g.columns = g.rows = 100;
  g.origin = {10, -20, 30};
  g.rowDirection = Eigen::Vector3d(1, 1, 0).normalized();
  g.columnDirection = Eigen::Vector3d(0, 0, -1);
  g.columnSpacing = 1.5;
  g.rowSpacing = 0.75;
  const Eigen::Vector3d x = g.toPatient(12.25, 40.5) + 3.0 * g.normal();
  const Eigen::Vector3d p = g.toPixel(x);
  EXPECT_NEAR(p[0], 12.25, 1e-12);
  EXPECT_NEAR(p[1], 40.5, 1e-12);
  EXPECT_NEAR(p[2], 3.0, 1e-12);
  g.columnSpacing = 0;
  EXPECT_NE(errorOf([&] { validateSliceGeometry(g, "img"); }).find("spacing"), std::string::npos);
  g.columnSpacing = 1.5;
  EXPECT_EQ(errorOf([&] { validateSliceGeometry(g, "img"); }), "");
  // Direction cosines: unit and orthogonal within 1e-3 (scanners round them), not beyond.
  g.columnDirection = Eigen::Vector3d(0, 0.0004, -1);
  EXPECT_EQ(errorOf([&] { validateSliceGeometry(g, "img"); }), "");
  g.columnDirection = Eigen::Vector3d(0.5, 0, -1).normalized();
  const std::string e = errorOf([&] { validateSliceGeometry(g, "img"); });
  EXPECT_NE(e.find("img: image orientation is not two unit, orthogonal direction cosines"), std::string::npos) << e;
  EXPECT_NE(e.find("row.column 0.316228"), std::string::npos) << e;
  g.rowDirection = g.columnDirection = Eigen::Vector3d::Zero();
  EXPECT_NE(errorOf([&] { validateSliceGeometry(g, "img"); }).find("|row| 0, |column| 0"), std::string::npos);
}
