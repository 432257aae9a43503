// Loading studies: DICOM folders grouped into slices, roles from orientation, clear errors.
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/SliceImageIO.h"
#include "tagmesh/segmentation/SeriesRole.h"
#include "tagmesh/segmentation/Study.h"
#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <vector>

namespace fs = std::filesystem;
using namespace tagmesh;
using tagmesh::test::errorOf;

namespace {
const fs::path kStudy = fs::path(TAGMESH_SOURCE_DIR) / "ExampleData/study";
}

TEST(Study, DicomFolderIsGroupedIntoSlicesWithRolesFromOrientation)
{
  const Study dicom = loadStudy(kStudy / "dicom");
  const Study manifest = loadStudy(kStudy);
  ASSERT_EQ(dicom.slices.size(), 9u);
  ASSERT_EQ(manifest.slices.size(), 9u);
  int sa = 0;
  for (std::size_t s = 0; s < dicom.slices.size(); ++s) {
    const StudyImage& d = dicom.slices[s];
    EXPECT_EQ(d.image.frameCount(), 20);
    EXPECT_FALSE(d.roleGiven);
    sa += d.role == SliceRole::SA;
    // The same slice in the manifest (series are numbered in slice order).
    const StudyImage& m = manifest.slices[s];
    EXPECT_EQ(d.role, m.role) << d.name;
    EXPECT_LT((d.image.geometry.origin - m.image.geometry.origin).norm(), 1e-3) << d.name;
    EXPECT_EQ(d.image.frames, m.image.frames) << d.name;
  }
  EXPECT_EQ(sa, 7);
  EXPECT_EQ(manifest.endSystolicFrame(), 7);
}

TEST(Study, SingleSliceStudyIsShortAxis)
{
  std::vector<StudyImage> one(1);
  one[0].image.geometry.columns = one[0].image.geometry.rows = 8;
  classifySliceRoles(one);
  EXPECT_EQ(one[0].role, SliceRole::SA);
}

TEST(Study, BadInputNamesTheProblem)
{
  EXPECT_NE(errorOf([] { loadStudy("/nonexistent/study"); }).find("no such study"), std::string::npos);
  const fs::path empty = test::tempDir("study-empty");
  fs::create_directories(empty);
  EXPECT_NE(errorOf([&] { loadStudy(empty); }).find("no DICOM images"), std::string::npos);
  // A manifest naming a missing file.
  const fs::path bad = test::tempDir("study-missing-file");
  fs::create_directories(bad);
  std::ofstream(bad / "study.json") << R"({"slices":[{"name":"SA01","role":"SA","file":"nifti/SA01.nii.gz"}]})";
  EXPECT_NE(errorOf([&] { loadStudy(bad); }).find("does not exist"), std::string::npos);
  // Mixed image sizes within one series: the file is named.
  const fs::path mixed = test::tempDir("study-mixed");
  SliceImage a = readDicomSeries(kStudy / "dicom/SA04");
  a.frames.resize(2);
  a.triggerTimes.resize(2);
  DicomIdentity id;
  id.studyUid = "1.2.3";
  id.seriesUid = "1.2.3.4";
  id.frameOfReferenceUid = "1.2.3.5";
  writeDicomSeries(a, id, mixed);
  SliceImage b = a;
  b.geometry.columns = b.geometry.rows = 64;
  for (auto& f : b.frames)
    f.assign(64 * 64, 100);
  b.frames.resize(1);
  b.triggerTimes = {80.0};
  const fs::path other = test::tempDir("study-mixed-other");
  writeDicomSeries(b, id, other);
  fs::copy_file(other / "IM_0001.dcm", mixed / "IM_0009.dcm");
  const std::string e = errorOf([&] { loadStudy(mixed); });
  EXPECT_NE(e.find("IM_0009.dcm"), std::string::npos) << e;
  EXPECT_NE(e.find("differs"), std::string::npos) << e;
}

// Some scanners leave TriggerTime out (all frames 0): InstanceNumber orders the frames. Two files
// of one frame (a copy, a second export) share both and are refused, naming the two files.
TEST(Study, FramesWithoutTriggerTimeAreOrderedByInstanceAndDuplicatesRefused)
{
  SliceImage a = readDicomSeries(kStudy / "dicom/SA04");
  a.frames.resize(3);
  a.triggerTimes.assign(3, 0.0);
  DicomIdentity id;
  id.studyUid = "1.2.3";
  id.seriesUid = "1.2.3.4";
  id.frameOfReferenceUid = "1.2.3.5";
  const fs::path dir = test::tempDir("study-no-trigger-time");
  writeDicomSeries(a, id, dir);
  // File names in the reverse order of the frames: the order must come from InstanceNumber.
  fs::rename(dir / "IM_0001.dcm", dir / "IM_0009.dcm");
  fs::rename(dir / "IM_0003.dcm", dir / "IM_0001.dcm");
  fs::rename(dir / "IM_0009.dcm", dir / "IM_0003.dcm");
  EXPECT_EQ(readDicomSeries(dir).frames, a.frames);
  ASSERT_EQ(loadStudy(dir).slices.size(), 1u);
  EXPECT_EQ(loadStudy(dir).slices[0].image.frames, a.frames);

  fs::copy_file(dir / "IM_0002.dcm", dir / "IM_0004.dcm");
  for (const auto& read : std::vector<std::function<void()>>{[&] { readDicomSeries(dir); }, [&] { loadStudy(dir); }}) {
    const std::string e = errorOf(read);
    EXPECT_NE(e.find((dir / "IM_0002.dcm").string() + " and " + (dir / "IM_0004.dcm").string() + ": "),
              std::string::npos)
        << e;
    EXPECT_NE(e.find("the same TriggerTime (0018,1060) 0 and InstanceNumber (0020,0013) 2"), std::string::npos) << e;
  }
}

TEST(Study, SeriesNamesGiveRolesWhereTheySayOne)
{
  const std::pair<const char*, std::optional<SliceRole>> cases[] = {
      {"cine_sa_3", SliceRole::SA},      {"SAX", SliceRole::SA},       {"CINE SHORT AXIS 5", SliceRole::SA},
      {"cine_2ch", SliceRole::LA},       {"4CH", SliceRole::LA},       {"cine3ch", SliceRole::LA},
      {"LVOT", SliceRole::LA},           {"CH2 cine", SliceRole::LA},  {"long axis", SliceRole::LA},
      {"sagittal localiser", std::nullopt}, {"cine_tagging_grid", std::nullopt}, {"S12", std::nullopt},
      {"sa and 4ch", std::nullopt}};
  for (const auto& [name, role] : cases)
    EXPECT_EQ(roleFromSeriesName(name), role) << name;
  // The name wins over the orientation: four parallel slices, one of them named 2ch.
  std::vector<StudyImage> slices(4);
  for (std::size_t k = 0; k < slices.size(); ++k) {
    slices[k].name = k == 2 ? "cine_2ch" : "cine_sa_" + std::to_string(k);
    slices[k].image.geometry.columns = slices[k].image.geometry.rows = 8;
  }
  classifySliceRoles(slices);
  for (std::size_t k = 0; k < slices.size(); ++k)
    EXPECT_EQ(slices[k].role, k == 2 ? SliceRole::LA : SliceRole::SA) << slices[k].name;
}
