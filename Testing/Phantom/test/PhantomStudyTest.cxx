// The phantom's written study: truths checked against an independent route (the forward
// map, the images themselves), DICOM/NIfTI geometry, determinism, ExampleData provenance
// and bad options.
#include "PhantomTestSupport.h"
#include "tagmesh/test/TestSupport.h"

#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/MeshMeasures.h"
#include "tagmesh/landmarks/PlanarPolygon.h"
#include "tagmesh/phantom/ImagingPlan.h"
#include "tagmesh/phantom/PhantomStudy.h"
#include "tagmesh/phantom/SubjectHeart.h"
#include "tagmesh/segmentation/ContourTable.h"
#include "tagmesh/segmentation/MarkerTable.h"
#include "tagmesh/segmentation/SliceImageIO.h"
#include "tagmesh/segmentation/StudyManifest.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;
using namespace tagmesh;
using namespace tagmesh::phantom;
using tagmesh::phantom::fixtures::bilinear;
using tagmesh::phantom::fixtures::distanceToPolygon;
using tagmesh::phantom::fixtures::readAll;
using tagmesh::phantom::fixtures::smallOptions;
using tagmesh::phantom::fixtures::treeContents;

namespace {

fs::path exampleStudy() { return test::exampleData() / "study"; }

PhantomOptions exampleOptions(const StudyManifest& m)
{
  PhantomOptions o;
  const auto& g = m.generator;
  o.seed = std::stoull(g.at("seed"));
  o.snr = std::stod(g.at("snr"));
  o.tagSpacing = std::stod(g.at("tag_spacing_mm"));
  o.tagAngle = std::stod(g.at("tag_angle_deg"));
  o.saSlices = std::stoi(g.at("sa_slices"));
  o.laSlices = std::stoi(g.at("la_slices"));
  o.frames = std::stoi(g.at("frames"));
  o.tags = g.at("tags") == "true";
  o.sliceThickness = std::stod(g.at("slice_thickness_mm"));
  o.sliceGap = std::stod(g.at("slice_gap_mm"));
  o.pixelSize = std::stod(g.at("pixel_size_mm"));
  o.matrix = std::stoi(g.at("matrix"));
  o.rrInterval = std::stod(g.at("rr_interval_ms"));
  o.variation = std::stod(g.at("variation"));
  // Realism keys are recorded only when on; slab_profile only since there were two.
  auto has = [&](const char* key) { return g.count(key) > 0; };
  o.refinedSlab = has("slab_profile") && parseSlabProfile(g.at("slab_profile"));
  if (has("matrix_rows"))
    o.matrixRows = std::stoi(g.at("matrix_rows"));
  if (has("misregistration_mm"))
    o.misregistration = std::stod(g.at("misregistration_mm"));
  if (has("coil_bias"))
    o.coilBias = std::stod(g.at("coil_bias"));
  if (has("papillary"))
    o.papillary = g.at("papillary") == "true";
  if (has("epicardial_fat_mm"))
    o.epicardialFat = std::stod(g.at("epicardial_fat_mm"));
  if (has("contrast"))
    o.contrast = parseContrast(g.at("contrast"));
  if (has("small_heart"))
    o.smallHeart = g.at("small_heart") == "true";
  if (has("blood_washout_frames"))
    o.bloodWashoutFrames = std::stoi(g.at("blood_washout_frames"));
  if (has("base_descent_mm"))
    o.baseDescent = std::stod(g.at("base_descent_mm"));
  return o;
}

Eigen::MatrixX2d planar(const std::vector<ContourPoint>& pts, const SliceGeometry& g)
{
  Eigen::MatrixX2d P(pts.size(), 2);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const Eigen::Vector3d p = g.toPixel(pts[k].x);
    P.row(k) << p[0], p[1];
  }
  return P;
}

} // namespace

TEST(ExampleData, IsWhatThePhantomProducesForItsRecordedOptions)
{
  const StudyManifest m = readStudyManifest(exampleStudy());
  const fs::path out = test::tempDir("example-regenerated");
  writePhantomStudy(exampleOptions(m), out);
  const auto expected = treeContents(exampleStudy());
  const auto actual = treeContents(out);
  ASSERT_EQ(expected.size(), actual.size());
  for (const auto& [name, bytes] : expected) {
    ASSERT_TRUE(actual.count(name)) << name;
    EXPECT_TRUE(actual.at(name) == bytes) << name << " differs";
  }
}

TEST(ExampleData, RealismOptionsRecordedInStudyJsonRegenerateTheStudy)
{
  // What the ExampleData test does for the plain phantom, for every realism key: study.json's
  // generator map read back by exampleOptions gives the same files byte for byte.
  PhantomOptions o = smallOptions(13);
  applyRealismHigh(o, {});
  o.matrixRows = 48;
  o.contrast = Contrast::Cine;
  const fs::path a = test::tempDir("realism-record"), b = test::tempDir("realism-regenerated");
  writePhantomStudy(o, a);
  writePhantomStudy(exampleOptions(readStudyManifest(a)), b);
  EXPECT_TRUE(treeContents(a) == treeContents(b));
}

TEST(Phantom, SameSeedSameFilesOtherSeedOtherSubject)
{
  const fs::path a = test::tempDir("seed-a"), b = test::tempDir("seed-b"), c = test::tempDir("seed-c");
  writePhantomStudy(smallOptions(11), a);
  writePhantomStudy(smallOptions(11), b);
  writePhantomStudy(smallOptions(12), c);
  EXPECT_TRUE(treeContents(a) == treeContents(b));
  const auto ta = treeContents(a), tc = treeContents(c);
  EXPECT_NE(ta.at("truth/subject.json"), tc.at("truth/subject.json"));
  EXPECT_NE(ta.at("truth/surface_f00.vtp"), tc.at("truth/surface_f00.vtp"));
  EXPECT_NE(ta.at("dicom/SA01/IM_0001.dcm"), tc.at("dicom/SA01/IM_0001.dcm"));
}

TEST(Phantom, DicomAndNiftiKeepGeometryAndPixels)
{
  const StudyManifest m = readStudyManifest(exampleStudy());
  const PhantomOptions o = exampleOptions(m);
  const SubjectHeart h = SubjectHeart::make(o.seed, o.variation, o.rrInterval);
  const ImagingPlan plan = planImaging(h, o);
  ASSERT_EQ(plan.slices.size(), m.slices.size());
  for (std::size_t s = 0; s < m.slices.size(); ++s) {
    const SliceImage dicom = readDicomSeries(exampleStudy() / m.slices[s].dicom);
    const SliceImage nifti = readSliceVolume(exampleStudy() / m.slices[s].file);
    const SliceGeometry& g = plan.slices[s].geometry;
    for (const SliceImage* img : {&dicom, &nifti}) {
      EXPECT_LT((img->geometry.origin - g.origin).norm(), 1e-4) << m.slices[s].name;
      EXPECT_LT((img->geometry.rowDirection - g.rowDirection).norm(), 1e-6);
      EXPECT_LT((img->geometry.columnDirection - g.columnDirection).norm(), 1e-6);
      EXPECT_NEAR(img->geometry.columnSpacing, g.columnSpacing, 1e-6);
      EXPECT_NEAR(img->geometry.rowSpacing, g.rowSpacing, 1e-6);
      EXPECT_NEAR(img->geometry.thickness, g.thickness, 1e-6);
      ASSERT_EQ(img->frameCount(), o.frames);
      for (int f = 0; f < o.frames; ++f)
        EXPECT_NEAR(img->triggerTimes[f], plan.triggerTimes[f], 1e-3);
    }
    EXPECT_TRUE(dicom.frames == nifti.frames) << m.slices[s].name;
  }
}

TEST(Phantom, DicomWrittenThenReadKeepsObliqueGeometryAndPixelsExactly)
{
  SliceImage img;
  SliceGeometry& g = img.geometry;
  g.columns = 37;
  g.rows = 23;
  g.origin = {-123.456789, 45.678912, 78.9};
  g.rowDirection = Eigen::Vector3d(0.6, 0.64, 0.48).normalized();
  g.columnDirection = g.rowDirection.cross(Eigen::Vector3d(0.1, -0.3, 0.9)).normalized();
  g.columnSpacing = 1.3671875;
  g.rowSpacing = 1.25;
  g.thickness = 6.5;
  for (int f = 0; f < 3; ++f) {
    std::vector<std::uint16_t> px(g.columns * g.rows);
    for (std::size_t i = 0; i < px.size(); ++i)
      px[i] = static_cast<std::uint16_t>((i * 7919 + f * 104729) % 4096);
    img.frames.push_back(px);
    img.triggerTimes.push_back(35.5 * f);
  }
  DicomIdentity id;
  id.studyUid = "2.25.1";
  id.seriesUid = "2.25.2";
  id.frameOfReferenceUid = "2.25.3";
  const fs::path dir = test::tempDir("dicom-roundtrip");
  writeDicomSeries(img, id, dir);
  const SliceImage back = readDicomSeries(dir);
  EXPECT_LT((back.geometry.origin - g.origin).norm(), 1e-4);
  EXPECT_LT((back.geometry.rowDirection - g.rowDirection).norm(), 1e-6);
  EXPECT_LT((back.geometry.columnDirection - g.columnDirection).norm(), 1e-6);
  EXPECT_NEAR(back.geometry.columnSpacing, g.columnSpacing, 1e-6);
  EXPECT_NEAR(back.geometry.rowSpacing, g.rowSpacing, 1e-6);
  EXPECT_NEAR(back.geometry.thickness, g.thickness, 1e-6);
  EXPECT_EQ(back.triggerTimes, img.triggerTimes);
  EXPECT_TRUE(back.frames == img.frames);
}

TEST(Phantom, DicomIsReadableByOtherTools)
{
  const fs::path file = exampleStudy() / "dicom/SA01/IM_0001.dcm";
  for (const char* tool : {"dcmdump", "gdcminfo"}) {
    const std::string probe = std::string("command -v ") + tool + " >/dev/null 2>&1";
    if (std::system(probe.c_str()) != 0)
      GTEST_SKIP() << tool << " not installed (scripts/install-deps.sh installs dcmtk and libgdcm-tools)";
  }
  const fs::path out = test::tempDir("dcmdump.txt");
  ASSERT_EQ(std::system(("dcmdump " + file.string() + " > " + out.string() + " 2>&1").c_str()), 0);
  const std::string dump = readAll(out);
  for (const char* key : {"MRImageStorage", "ImagePositionPatient", "ImageOrientationPatient", "PixelSpacing",
                          "SliceThickness", "TriggerTime"})
    EXPECT_NE(dump.find(key), std::string::npos) << key;
  EXPECT_EQ(std::system(("gdcminfo " + file.string() + " > /dev/null 2>&1").c_str()), 0);
}

TEST(Phantom, EveryTrueMarkerLiesInTheTrueMyocardiumOfItsSlice)
{
  const StudyManifest m = readStudyManifest(exampleStudy());
  const auto contours = readContours(exampleStudy() / "truth/contours.csv");
  const auto markers = readMarkers(exampleStudy() / "truth/markers.csv");
  ASSERT_GT(markers.size(), 1000u);
  std::map<std::tuple<std::string, int, std::string>, std::vector<ContourPoint>> byKey;
  for (const auto& c : contours)
    byKey[{c.slice, c.frame, c.label}].push_back(c);
  std::map<std::string, SliceGeometry> geometry;
  for (const auto& s : m.slices)
    geometry[s.name] = readSliceVolume(exampleStudy() / s.file).geometry;
  for (const auto& mk : markers) {
    const SliceGeometry& g = geometry.at(mk.slice);
    const Eigen::Vector3d p = g.toPixel(mk.x);
    EXPECT_LT(std::abs(p[2]), 1e-3) << "marker " << mk.id << " off its slice plane";
    const auto& epi = byKey[{mk.slice, mk.frame, "epi"}];
    ASSERT_GE(epi.size(), 3u) << mk.slice << " frame " << mk.frame;
    // Contours are 1.5 mm chords of the true curve: a marker within 0.02 mm of the
    // polygon (the chord's sagitta) counts as on it.
    const Eigen::MatrixX2d epiPoly = planar(epi, g);
    const bool inside = pointInPolygon(epiPoly, {p[0], p[1]}) ||
                        distanceToPolygon(epiPoly, {p[0], p[1]}) * g.columnSpacing < 0.02;
    EXPECT_TRUE(inside) << "marker " << mk.id << " frame " << mk.frame << " is "
                        << distanceToPolygon(epiPoly, {p[0], p[1]}) * g.columnSpacing << " mm outside the epicardium";
    const auto it = byKey.find({mk.slice, mk.frame, "endo"});
    if (it != byKey.end())
      EXPECT_FALSE(pointInPolygon(planar(it->second, g), {p[0], p[1]})) << "marker " << mk.id << " in the cavity";
  }
}

TEST(Phantom, MarkersFollowTheirTagLinesThroughEveryFrame)
{
  const StudyManifest m = readStudyManifest(exampleStudy());
  const PhantomOptions o = exampleOptions(m);
  const SubjectHeart h = SubjectHeart::make(o.seed, o.variation, o.rrInterval);
  const ImagingPlan plan = planImaging(h, o);
  const auto markers = readMarkers(exampleStudy() / "truth/markers.csv");
  std::map<long, std::tuple<std::string, int, int>> idToLines;
  std::map<long, int> framesSeen;
  std::map<std::string, const PlannedSlice*> slices;
  for (const auto& s : plan.slices)
    slices[s.name] = &s;
  for (const auto& mk : markers) {
    const auto key = std::make_tuple(mk.slice, mk.i, mk.j);
    const auto [it, inserted] = idToLines.emplace(mk.id, key);
    EXPECT_TRUE(it->second == key) << "id " << mk.id << " changed its tag lines";
    ++framesSeen[mk.id];
    // Independent route: the material point under the marker, carried back to end-diastole
    // with the forward map, lies on tag planes i and j.
    const double t = plan.triggerTimes[mk.frame];
    Eigen::Vector3d X, xED;
    h.scannerToMaterial(mk.x, t, X, xED);
    EXPECT_LT((h.materialToScanner(X, t) - mk.x).norm(), 1e-3);
    const Eigen::Vector3d ed = h.materialToScanner(X, 0.0);
    const PlannedSlice& ps = *slices.at(mk.slice);
    EXPECT_NEAR(tagCoordinate(plan, ps.tags[0], ed), mk.i, 2e-4) << "id " << mk.id << " frame " << mk.frame;
    EXPECT_NEAR(tagCoordinate(plan, ps.tags[1], ed), mk.j, 2e-4) << "id " << mk.id << " frame " << mk.frame;
  }
  // Most markers are tracked through the whole cycle (a few enter/leave with through-plane motion).
  int full = 0;
  for (const auto& [id, n] : framesSeen)
    full += n == o.frames;
  EXPECT_GT(full, static_cast<int>(0.6 * framesSeen.size()));
}

TEST(Phantom, ImagesAreDarkAtTheTrueTagIntersections)
{
  // The rendered tags and the truth agree: marker positions fall on dark tag crossings, the
  // centres between tag lines are bright, at end-diastole and at end-systole.
  const StudyManifest m = readStudyManifest(exampleStudy());
  const auto markers = readMarkers(exampleStudy() / "truth/markers.csv");
  std::map<std::string, SliceImage> images;
  for (const auto& s : m.slices)
    if (s.role == SliceRole::SA)
      images[s.name] = readSliceVolume(exampleStudy() / s.file);
  for (int frame : {0, 7}) {
    double onTag = 0, between = 0;
    int n = 0;
    for (const auto& mk : markers) {
      if (mk.frame != frame)
        continue;
      const SliceImage& img = images.at(mk.slice);
      onTag += bilinear(img, frame, mk.u, mk.v);
      ++n;
    }
    // Bright reference: myocardial pixels half a tag spacing from a marker along both families.
    int nb = 0;
    for (const auto& mk : markers) {
      if (mk.frame != frame)
        continue;
      const SliceImage& img = images.at(mk.slice);
      const StudySlice& s = *std::find_if(m.slices.begin(), m.slices.end(),
                                          [&](const StudySlice& x) { return x.name == mk.slice; });
      const double a = s.tagAngles[0] * M_PI / 180, half = 0.5 * s.tagSpacing / img.geometry.columnSpacing;
      // Along the diagonal between the two line directions: the centre of a bright square.
      const double du = half * (std::cos(a) + std::cos(a + M_PI / 2)), dv = half * (std::sin(a) + std::sin(a + M_PI / 2));
      between += bilinear(img, frame, mk.u + du, mk.v + dv);
      ++nb;
    }
    ASSERT_GT(n, 100);
    EXPECT_LT(onTag / n, 0.6 * between / nb) << "frame " << frame;
  }
}

TEST(Phantom, TrueSurfaceFilesAreClosedAndKeepTheMyocardialVolume)
{
  const StudyManifest m = readStudyManifest(exampleStudy());
  const int frames = std::stoi(m.generator.at("frames"));
  const double v0 = enclosedVolume(readTriangleMesh(exampleStudy() / "truth/surface_f00.vtp"));
  EXPECT_GT(v0 / 1000, 100.0);
  for (int f = 0; f < frames; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "truth/surface_f%02d.vtp", f);
    const TriangleMesh mesh = readTriangleMesh(exampleStudy() / name);
    EXPECT_TRUE(meshTopology(mesh).closedManifold()) << name;
    EXPECT_NEAR(enclosedVolume(mesh) / v0, 1.0, 0.01) << name; // incompressible myocardium
  }
}

TEST(PhantomCommand, NonsenseOptionsFailWithOneLineAndWriteNothing)
{
  const fs::path out = test::tempDir("bad-options");
  const fs::path file = test::tempDir("a-file");
  std::ofstream(file) << "x";
  const std::vector<std::string> cases = {
      "--tag-spacing -7", "--sa-slices 0", "--frames 0", "--snr 0", "--tag-angle 400", "--matrix 5",
      "--seed banana", "--snr nan", "--variation -1", "--unknown-option 3", "--matrix 64 5", "--matrix 1 2 3",
      "--coil-bias 1.5", "--contrast sepia", "--realism extreme"}; // the other realism values: RealismTest, BadInput
  for (const auto& c : cases) {
    const auto r = test::runTagmesh("phantom -o " + out.string() + " " + c);
    EXPECT_EQ(r.exitCode, 2) << c << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c << " left " << out;
  }
  // Output folder that cannot be created: below a regular file, or a file itself.
  for (const fs::path& bad : {file / "study", file}) {
    const auto r = test::runTagmesh("phantom --frames 1 --sa-slices 1 --la-slices 0 -o " + bad.string());
    EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_EQ(readAll(file), "x");
}
