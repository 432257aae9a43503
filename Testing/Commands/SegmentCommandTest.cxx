// `tagmesh segment`: outputs on the example study, and refusals that leave nothing behind.
#include "tagmesh/segmentation/ContourTable.h"
#include "tagmesh/segmentation/MarkerTable.h"
#include "tagmesh/segmentation/SegmentationAgreement.h"
#include "tagmesh/segmentation/SliceImageIO.h"
#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <set>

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
  // The demo's slices are all sure; every SA slice has its confidence terms.
  const auto j = nlohmann::json::parse(std::ifstream(out / "segmentation.json"));
  EXPECT_TRUE(j["unsure_slices"].empty()) << j["unsure_slices"].dump();
  for (const auto& sl : j["slices"])
    if (sl["role"] == "SA") {
      ASSERT_TRUE(sl.contains("confidence")) << sl["name"];
      EXPECT_GE(sl["confidence"]["value"].get<double>(), 0.5) << sl["name"];
      EXPECT_LE(sl["confidence"]["value"].get<double>(), 1.0) << sl["name"];
    }
}

TEST(SegmentCommand, SlicesOnTheWrongStructureAreNamedUnsure)
{
  // A small heart with every realism option: the contours of its apical slice SA06 miss the
  // wall (Dice about 0.15). It is named in unsure_slices; the slices of Dice >= 0.92 are not.
  // (Of seeds 1-21 of these studies it is the one slice under 0.88.)
  const fs::path dir = test::tempDir("segment-unsure");
  ASSERT_EQ(test::runTagmesh("phantom --realism high --seed 21 --frames 4 --matrix 160 --pixel-size 1.8 -o " +
                             (dir / "study").string()).exitCode, 0);
  const auto r = test::runTagmesh("segment " + (dir / "study").string() + " --no-pictures -o " + (dir / "out").string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::map<std::string, std::vector<double>> dice;
  for (const ContourAgreement& a :
       compareContours(readContours(dir / "out/contours.csv"), readContours(dir / "study/truth/contours.csv")))
    if (a.inReference && a.slice.rfind("SA", 0) == 0)
      dice[a.slice].push_back(a.inResult ? a.dice : 0.0);
  std::set<std::string> unsure;
  const auto j = nlohmann::json::parse(std::ifstream(dir / "out/segmentation.json"));
  for (const auto& u : j["unsure_slices"])
    unsure.insert(u["name"].get<std::string>());
  int bad = 0, good = 0;
  for (auto& [slice, d] : dice) {
    std::sort(d.begin(), d.end());
    const double m = d[d.size() / 2];
    if (m < 0.5) {
      ++bad;
      EXPECT_TRUE(unsure.count(slice)) << slice << " Dice " << m;
    } else if (m >= 0.92) {
      ++good;
      EXPECT_FALSE(unsure.count(slice)) << slice << " Dice " << m;
    }
  }
  EXPECT_GE(bad, 1);
  EXPECT_GE(good, 3);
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

namespace {

void dcmodify(const std::string& args, const fs::path& file)
{
  const std::string cmd = "dcmodify -nb -q " + args + " " + file.string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

} // namespace

TEST(SegmentCommand, ALocaliserAndAnRVViewAreLeftOutAndReported)
{
  // ExampleData's DICOM folder with two series a real study brings: a one-image localiser
  // (another series), and the second long-axis view moved 30 mm along its normal, so that it
  // misses the LV axis (as an RV view does). Both are left out and named in
  // segmentation.json; the rest is segmented as before.
  const fs::path dir = test::tempDir("segment-left-out");
  fs::create_directories(dir);
  fs::copy(fs::path(TAGMESH_SOURCE_DIR) / "ExampleData/study/dicom", dir / "dicom", fs::copy_options::recursive);
  fs::create_directories(dir / "dicom/LOC");
  fs::copy(dir / "dicom/SA04/IM_0001.dcm", dir / "dicom/LOC/IM_0001.dcm");
  dcmodify("-m \"(0020,000e)=2.25.4242\" -m \"(0008,103e)=localiser\" -m \"(0020,0011)=99\"",
           dir / "dicom/LOC/IM_0001.dcm");
  const SliceImage la = readDicomSeries(dir / "dicom/LA02");
  const Eigen::Vector3d o = la.geometry.origin + 30.0 * la.geometry.normal();
  for (const auto& e : fs::directory_iterator(dir / "dicom/LA02"))
    dcmodify("-m \"(0020,0032)=" + std::to_string(o.x()) + "\\\\" + std::to_string(o.y()) + "\\\\" +
                 std::to_string(o.z()) + "\"",
             e.path());
  const fs::path out = dir / "out";
  const auto r = test::runTagmesh("segment " + (dir / "dicom").string() + " --no-markers --no-pictures -o " +
                                  out.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream in(out / "segmentation.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["series_left_out"].size(), 1u);
  EXPECT_EQ(j["series_left_out"][0]["name"], "localiser");
  int saWithContours = 0;
  for (const auto& s : j["slices"]) {
    const std::string name = s["name"];
    if (name.find("LA02") != std::string::npos) {
      EXPECT_EQ(s["frames_with_contours"], 0);
      EXPECT_EQ(s["frames_left_out"].value("the plane misses the LV axis (no long-axis view of the LV)", 0), 20);
    } else if (s["role"] == "SA") {
      saWithContours += s["frames_with_contours"].get<int>() > 0;
    }
  }
  EXPECT_EQ(saWithContours, 7);
}

namespace {

// `tagmesh phantom OPTIONS` into dir/study, segmented (contours only) into dir/out; the
// agreement of its contours with the study's truth.
std::vector<ContourAgreement> phantomContourAgreement(const fs::path& dir, const std::string& options)
{
  const auto p = test::runTagmesh("phantom " + options + " -o " + (dir / "study").string());
  EXPECT_EQ(p.exitCode, 0) << p.err;
  const auto r = test::runTagmesh("segment " + (dir / "study").string() + " --no-markers --no-pictures -o " +
                                  (dir / "out").string());
  EXPECT_EQ(r.exitCode, 0) << r.err;
  if (p.exitCode != 0 || r.exitCode != 0)
    return {};
  return compareContours(readContours(dir / "out/contours.csv"), readContours(dir / "study/truth/contours.csv"));
}

} // namespace

TEST(SegmentCommand, ExpertContoursAreKeptAtTheirFrameAndCarriedToEndSystole)
{
  // Semi-automatic use: an expert's end-diastolic contours (the truth's) of every SA slice of
  // hard phantoms (misregistration, coil bias, papillary muscles, fat, a small heart) come back
  // as drawn at end-diastole, and the propagated end-systolic contours score Dice >= 0.90.
  // Automatic, the same studies' end-diastolic slices scored 0.83-0.96.
  for (int seed : {3, 8, 9}) {
    const std::string tag = "seed " + std::to_string(seed);
    const fs::path dir = test::tempDir("segment-expert-" + std::to_string(seed));
    const auto p = test::runTagmesh("phantom --realism high --seed " + std::to_string(seed) +
                                    " --sa-slices 4 --la-slices 0 --frames 10 --matrix 160 --pixel-size 1.6 -o " +
                                    (dir / "study").string());
    ASSERT_EQ(p.exitCode, 0) << p.err;
    const auto truth = readContours(dir / "study/truth/contours.csv");
    std::vector<ContourPoint> drawn;
    for (const ContourPoint& c : truth)
      if (c.frame == 0)
        drawn.push_back(c);
    writeContours(drawn, dir / "drawn.csv");
    const auto r = test::runTagmesh("segment " + (dir / "study").string() + " --no-markers --no-pictures --init-contours " +
                                    (dir / "drawn.csv").string() + " -o " + (dir / "out").string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto ours = readContours(dir / "out/contours.csv");
    std::map<std::string, Eigen::Vector3d> given;
    for (const ContourPoint& c : drawn)
      given[c.slice + " " + c.label + " " + std::to_string(c.index)] = c.x;
    std::size_t kept = 0;
    for (const ContourPoint& c : ours)
      if (c.frame == 0) {
        const auto it = given.find(c.slice + " " + c.label + " " + std::to_string(c.index));
        ASSERT_NE(it, given.end()) << tag << " " << c.slice << " " << c.label << " " << c.index;
        EXPECT_LE((c.x - it->second).norm(), 2e-4) << tag << " " << c.slice; // 4 decimals in the tables
        ++kept;
      }
    EXPECT_EQ(kept, drawn.size()) << tag;
    const int es = nlohmann::json::parse(std::ifstream(dir / "out/segmentation.json"))["end_systolic_frame"];
    int scored = 0;
    for (const ContourAgreement& a : compareContours(ours, truth))
      if (a.frame == es && a.inReference) {
        ++scored;
        ASSERT_TRUE(a.inResult) << tag << " " << a.slice;
        EXPECT_GE(a.dice, 0.90) << tag << " " << a.slice;
      }
    EXPECT_GE(scored, 3) << tag;
  }
}

TEST(SegmentCommand, ExpertLongAxisAndApicalEpicardiumOnlyContoursAreKept)
{
  // An expert's end-diastolic contours of every slice, long-axis views included (open curves)
  // and an apical slice drawn with its epicardium alone: all come back as drawn, and the
  // long-axis views are propagated to every frame.
  const fs::path dir = test::tempDir("segment-expert-la");
  ASSERT_EQ(test::runTagmesh("phantom --seed 5 --sa-slices 4 --la-slices 2 --frames 6 --matrix 160 --pixel-size 1.6 -o " +
                             (dir / "study").string()).exitCode, 0);
  std::vector<ContourPoint> drawn;
  for (const ContourPoint& c : readContours(dir / "study/truth/contours.csv"))
    if (c.frame == 0 && !(c.slice == "SA04" && c.label == "endo"))
      drawn.push_back(c);
  writeContours(drawn, dir / "drawn.csv");
  const auto r = test::runTagmesh("segment " + (dir / "study").string() + " --no-markers --no-pictures --init-contours " +
                                  (dir / "drawn.csv").string() + " -o " + (dir / "out").string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::map<std::string, Eigen::Vector3d> ours;
  std::set<std::pair<std::string, int>> laFrames;
  for (const ContourPoint& c : readContours(dir / "out/contours.csv")) {
    if (c.frame == 0)
      ours[c.slice + " " + c.label + " " + std::to_string(c.index)] = c.x;
    if (c.slice.rfind("LA", 0) == 0)
      laFrames.insert({c.slice, c.frame});
  }
  int la = 0;
  for (const ContourPoint& c : drawn) {
    const auto it = ours.find(c.slice + " " + c.label + " " + std::to_string(c.index));
    ASSERT_NE(it, ours.end()) << c.slice << " " << c.label << " " << c.index;
    EXPECT_LE((it->second - c.x).norm(), 2e-4) << c.slice;
    la += c.slice.rfind("LA", 0) == 0;
  }
  EXPECT_GT(la, 0);
  EXPECT_EQ(ours.count("SA04 endo 0"), 0u);
  EXPECT_EQ(laFrames.size(), 12u); // 2 views x 6 frames
}

namespace {

// Each SA slice's median myocardium Dice over the frames the truth has (0 where we have none).
std::map<std::string, double> sliceDice(const fs::path& out, const fs::path& truth)
{
  std::map<std::string, std::vector<double>> d;
  for (const ContourAgreement& a : compareContours(readContours(out / "contours.csv"), readContours(truth)))
    if (a.inReference && a.slice.rfind("SA", 0) == 0)
      d[a.slice].push_back(a.inResult ? a.dice : 0.0);
  std::map<std::string, double> m;
  for (auto& [slice, v] : d) {
    std::sort(v.begin(), v.end());
    m[slice] = v[v.size() / 2];
  }
  return m;
}

} // namespace

TEST(SegmentCommand, ASeedOrClickedPointsAreNeverWorseThanAutomatic)
{
  // On tagged, cine and untagged phantoms (realism on and off): --seed at the mid slice's
  // true cavity centre, and --points 5 mm off each slice's true centre (a hand's click), give
  // every SA slice a Dice at least the automatic one's (0.01 for noise).
  const std::vector<std::string> variants = {
      "--realism high --seed 21 --frames 4 --matrix 160 --pixel-size 1.8",
      "--realism high --contrast cine --seed 22 --frames 4 --matrix 160 --pixel-size 1.8",
      "--no-tags --seed 9374 --snr 8.4 --sa-slices 8 --la-slices 0 --frames 4 --matrix 222 206 --pixel-size 2.087",
      "--realism high --seed 25 --frames 4 --matrix 190 --pixel-size 2.0 --snr 10",
      "--seed 26 --frames 4 --matrix 170 --pixel-size 1.7 --tag-spacing 6"};
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const fs::path dir = test::tempDir("segment-clicks-" + std::to_string(v));
    ASSERT_EQ(test::runTagmesh("phantom " + variants[v] + " -o " + (dir / "study").string()).exitCode, 0);
    std::map<std::string, std::vector<Eigen::Vector3d>> endo;
    for (const ContourPoint& p : readContours(dir / "study/truth/contours.csv"))
      if (p.frame == 0 && p.label == "endo" && p.slice.rfind("SA", 0) == 0)
        endo[p.slice].push_back(p.x);
    std::ofstream points(dir / "points.csv");
    points << "slice,x,y,z\n";
    Eigen::Vector3d seed = Eigen::Vector3d::Zero();
    std::size_t k = 0;
    for (const auto& [slice, pts] : endo) {
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (const auto& p : pts)
        c += p;
      c /= pts.size();
      const Eigen::Vector3d click = c + std::min(5.0, 0.6 * (pts[0] - c).norm()) * (pts[0] - c).normalized();
      points << slice << ',' << click.x() << ',' << click.y() << ',' << click.z() << '\n';
      if (k++ == endo.size() / 2)
        seed = c;
    }
    points.close();
    const std::string study = (dir / "study").string(), truth = (dir / "study/truth/contours.csv").string();
    const std::string base = "segment " + study + " --no-markers --no-pictures -o ";
    ASSERT_EQ(test::runTagmesh(base + (dir / "auto").string()).exitCode, 0) << variants[v];
    ASSERT_EQ(test::runTagmesh(base + (dir / "seed").string() + " --seed " + std::to_string(seed.x()) + " " +
                               std::to_string(seed.y()) + " " + std::to_string(seed.z()))
                  .exitCode,
              0);
    ASSERT_EQ(test::runTagmesh(base + (dir / "points").string() + " --points " + (dir / "points.csv").string()).exitCode,
              0);
    const auto automatic = sliceDice(dir / "auto", truth);
    for (const char* run : {"seed", "points"}) {
      const auto given = sliceDice(dir / run, truth);
      for (const auto& [slice, d] : automatic) {
        ASSERT_TRUE(given.count(slice)) << variants[v] << " " << run << " " << slice;
        EXPECT_GE(given.at(slice), d - 0.01) << variants[v] << " " << run << " " << slice;
      }
    }
  }
}

TEST(SegmentCommand, AStudyWithOneShortAxisSliceStillGivesItsLongAxisContours)
{
  // One SA slice gives no line through cavity centres: the LV axis is its normal through the
  // cavity, oriented by anatomy. The long-axis slices were left out whole before. Their curves
  // reach the base: each end within 8 mm of an end of the true curve (rays from half way to
  // the apex stopped 8-15 mm short along the axis; ExampleData's 9-slice study: median 2.1,
  // 90th percentile 6.6 mm).
  for (int seed : {25910, 36266, 7}) {
    const fs::path dir = test::tempDir("segment-one-sa-" + std::to_string(seed));
    int scored = 0;
    for (const ContourAgreement& a :
         phantomContourAgreement(dir, "--seed " + std::to_string(seed) +
                                          " --sa-slices 1 --la-slices 2 --frames 2 --matrix 160 --pixel-size 1.6")) {
      if (a.slice.rfind("LA", 0) != 0 || !a.inReference)
        continue;
      ++scored;
      ASSERT_TRUE(a.inResult) << "seed " << seed << " " << a.slice << " frame " << a.frame;
      EXPECT_LE(a.endoDistance, 1.5) << "seed " << seed << " " << a.slice << " frame " << a.frame;
      EXPECT_LE(a.epiDistance, 1.5) << "seed " << seed << " " << a.slice << " frame " << a.frame;
    }
    EXPECT_EQ(scored, 4) << "seed " << seed; // 2 LA slices x 2 frames
    std::map<std::string, std::vector<Eigen::Vector3d>> ours, truth;
    for (const ContourPoint& p : readContours(dir / "out/contours.csv"))
      ours[p.slice + " " + p.label + " frame " + std::to_string(p.frame)].push_back(p.x);
    for (const ContourPoint& p : readContours(dir / "study/truth/contours.csv"))
      truth[p.slice + " " + p.label + " frame " + std::to_string(p.frame)].push_back(p.x);
    for (const auto& [key, curve] : ours) {
      if (key.rfind("LA", 0) != 0 || !truth.count(key))
        continue;
      const auto& t = truth[key];
      for (const Eigen::Vector3d& end : {curve.front(), curve.back()})
        EXPECT_LE(std::min((end - t.front()).norm(), (end - t.back()).norm()), 8.0) << "seed " << seed << " " << key;
    }
  }
}

TEST(SegmentCommand, AnApicalWallIsNotTheTailOfTheCavityEdge)
{
  // 1.3 mm pixels, 8 mm slab: at the apex the cavity edge is blurred over 4 px, and its noisy
  // tail, 2 px out, was the strongest edge beyond the 3 mm minimum wall. Seed 76084's apical
  // slice had its epicardium 7.8 px inside the truth's (Dice 0.13); searched again towards the
  // other slices' wall thickness it is within 3 px on every slice of these seeds: 2.67 px at
  // most, seed 76084's SA08 at end-diastole, whose epicardium lies 1.8 px (mean) inside the
  // truth's, 1.4 px when the phantom sampled 4 heights through the slab (the apical
  // epicardium's bias, docs/segmentation.md). The apical cap past the cavity (SA09, no
  // endocardium) is ApicalCapStudyTest's.
  for (int seed : {76084, 11, 202, 3003}) {
    int scored = 0;
    const fs::path dir = test::tempDir("segment-apical-wall-" + std::to_string(seed));
    const std::vector<ContourAgreement> agreement =
        phantomContourAgreement(dir, "--seed " + std::to_string(seed) +
                                         " --snr 14.7 --sa-slices 9 --la-slices 0 --frames 2 --pixel-size 1.324"
                                         " --matrix 160 160 --tag-spacing 7.921 --tag-angle 29.443");
    std::set<std::string> withCavity;
    for (const ContourPoint& p : readContours(dir / "out/contours.csv"))
      if (p.label == "endo")
        withCavity.insert(p.slice + " " + std::to_string(p.frame));
    for (const ContourAgreement& a : agreement) {
      if (a.slice.rfind("SA", 0) != 0 || !a.inReference || !a.inResult ||
          !withCavity.count(a.slice + " " + std::to_string(a.frame)))
        continue;
      ++scored;
      EXPECT_LE(a.epiDistance, 3.0) << "seed " << seed << " " << a.slice << " frame " << a.frame;
      EXPECT_GE(a.dice, 0.7) << "seed " << seed << " " << a.slice << " frame " << a.frame;
    }
    EXPECT_GE(scored, 14) << "seed " << seed;
  }
}

TEST(SegmentCommand, ABloodPoolInsideABrightRingIsFound)
{
  // A large field of view (223 x 2.09 mm) with 7 mm tags at 42 degrees: above the blood
  // level the tags and fat join into a ring around the heart, and the pool lies in its hole.
  // Only outer outlines were candidates, so the pool was not one: 6 of seeds 1-10 with one SA
  // slice were refused ("no blood pool found"), and with 5 SA slices 3 of 4 left 3 slices
  // out. Every region's outline is a candidate now; the pool is found, at the seeded Dice.
  for (int seed : {1, 4}) {
    const fs::path dir = test::tempDir("segment-pool-in-ring-" + std::to_string(seed));
    ASSERT_EQ(test::runTagmesh("phantom --seed " + std::to_string(seed) +
                               " --snr 29 --sa-slices 1 --la-slices 3 --frames 4 --pixel-size 2.09 --matrix 223 "
                               "--tag-spacing 7.07 --tag-angle 42 -o " + (dir / "study").string())
                  .exitCode,
              0);
    const auto r = test::runTagmesh("segment " + (dir / "study").string() + " --no-pictures -o " + (dir / "out").string());
    ASSERT_EQ(r.exitCode, 0) << "seed " << seed << ": " << r.err;
    const auto dice = sliceDice(dir / "out", dir / "study/truth/contours.csv");
    ASSERT_EQ(dice.count("SA01"), 1u) << "seed " << seed;
    EXPECT_GE(dice.at("SA01"), 0.93) << "seed " << seed; // measured 0.962-0.967 (6 frames)
  }
}

TEST(SegmentCommand, AFaintCineLongAxisEpicardiumIsNotTheCavityEdgesTail)
{
  // Cine: the wall (0.25 of the signal) against mediastinum or liver (0.30-0.35) is a faint
  // edge beside the bright cavity's, whose blurred tail won at the least wall thickness: these
  // long-axis epicardia lay 6.9 and 3.6 px inside the truth's at end-diastole. Searched again
  // towards the SA slices' wall, every LA curve is within 1.5 px (2 px at the second frame).
  for (const char* options :
       {"--seed 47542 --snr 11.456 --sa-slices 3 --la-slices 1 --pixel-size 1.205 --matrix 178 178 --base-descent 8.926 "
        "--papillary",
        "--seed 77925 --snr 28.11 --sa-slices 7 --la-slices 3 --pixel-size 1.974 --matrix 239 239 --coil-bias 0.134"}) {
    const std::string seed = std::string(options).substr(7, 5);
    int scored = 0;
    for (const ContourAgreement& a : phantomContourAgreement(test::tempDir("segment-cine-la-" + seed),
                                                             std::string(options) + " --contrast cine --frames 2")) {
      if (a.slice.rfind("LA", 0) != 0 || !a.inReference)
        continue;
      ++scored;
      ASSERT_TRUE(a.inResult) << "seed " << seed << " " << a.slice << " frame " << a.frame;
      EXPECT_LE(a.endoDistance, 1.5) << "seed " << seed << " " << a.slice << " frame " << a.frame;
      EXPECT_LE(a.epiDistance, a.frame == 0 ? 1.5 : 2.0) << "seed " << seed << " " << a.slice << " frame " << a.frame;
    }
    EXPECT_GE(scored, 2) << "seed " << seed;
  }
}

TEST(SegmentCommand, BasalFramesWhoseWallHasNotDarkenedAreKept)
{
  // A small heart's apical pools blur darker, raising the study's wall/blood median, and the
  // long-axis views' annulus is a few mm off with misregistration: either alone took basal
  // frames out that the truth has the LV in (sweep variant 30: SA02 and SA03 at end-systole;
  // variant 11, untagged at SNR 6: SA01 at frame 4). The wall's own level had not darkened.
  const std::vector<std::pair<std::string, std::set<std::string>>> variants = {
      {"--seed 6712 --snr 26.587 --sa-slices 8 --la-slices 3 --frames 12 --pixel-size 1.932 --matrix 216 208"
       " --tag-spacing 5.627 --tag-angle 6.115 --misregistration 2.074 --coil-bias 0.102 --epicardial-fat 3.798"
       " --base-descent 10.234 --blood-washout-frames 2 --papillary --small-heart",
       {"SA02", "SA03", "SA04", "SA05", "SA06", "SA07"}},
      {"--seed 55661 --snr 6.121 --sa-slices 3 --la-slices 1 --frames 25 --pixel-size 1.347 --matrix 162 162"
       " --no-tags",
       {"SA01", "SA02", "SA03"}}};
  for (std::size_t v = 0; v < variants.size(); ++v) {
    int scored = 0;
    for (const ContourAgreement& a : phantomContourAgreement(
             test::tempDir("segment-basal-kept-" + std::to_string(v)), variants[v].first))
      if (a.inReference && variants[v].second.count(a.slice)) {
        ++scored;
        EXPECT_TRUE(a.inResult) << "variant " << v << " " << a.slice << " frame " << a.frame << " was left out";
      }
    EXPECT_GE(scored, 40) << "variant " << v;
  }
}
