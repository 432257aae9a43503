// `tagmesh fit` and `tagmesh demo`: every stage written, the fit scored against the phantom's
// true surface, and a failure in a late stage that leaves nothing behind.
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/segmentation/ContourTable.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/LandmarkTable.h"
#include "tagmesh/segmentation/MarkerTable.h"
#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;
using namespace tagmesh;

namespace {

const fs::path kData = fs::path(TAGMESH_SOURCE_DIR) / "ExampleData";

std::string readText(const fs::path& p)
{
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json readJson(const fs::path& p)
{
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

} // namespace

TEST(FitCommand, TrueContoursFitTheTrueSurface)
{
  // The fit alone (contours given): ExampleData's true end-diastolic contours.
  const fs::path out = test::tempDir("fit-contours");
  const auto r = test::runTagmesh("fit --contours " + (kData / "study/truth/contours.csv").string() + " --truth " +
                                  (kData / "study/truth/surface_f00.vtp").string() + " -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* f : {"model_remeshed.vtp", "landmarks.csv", "landmarks_image.vtp", "landmarks_model.vtp",
                        "pass1.vtp", "global.vtp", "lsd.vtp", "fitted.vtp", "tps.vtp", "summary.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto s = readJson(out / "summary.json");
  EXPECT_EQ(s["landmarks"], 7 * 2 * 16 + 2 * 2 * 12); // no apex landmarks by default
  // Soft landmarks: the surface passes near them, not through them (measured 0.08 / 1.41 mm).
  EXPECT_LE(s["landmark_residual_mm"]["mean"].get<double>(), 0.2);
  EXPECT_LE(s["landmark_residual_mm"]["max"].get<double>(), 2.0);
  EXPECT_LE(s["distance_to_truth_mm"]["mean"].get<double>(), 0.15); // measured 0.075
  EXPECT_LE(s["distance_to_truth_mm"]["hausdorff"].get<double>(), 3.0);
  EXPECT_GE(s["quality"]["mean"].get<double>(), 0.9);
  EXPECT_GT(s["quality"]["mean"].get<double>(), s["tps"]["quality"]["mean"].get<double>());
  EXPECT_EQ(readTriangleMesh(out / "fitted.vtp").V.rows(), s["model"]["fitted_vertices"].get<long>());
  // Fold-free, sliver-free, and true contours need no slice correction.
  EXPECT_EQ(s["folds"]["fitted"]["self_intersecting_triangles"], 0);
  EXPECT_EQ(s["folds"]["fitted"]["flipped_triangles"], 0);
  EXPECT_GE(s["quality"]["min"].get<double>(), 0.2);
  EXPECT_LT(s["slice_correction"]["largest_shift_mm"].get<double>(), 0.3);
  EXPECT_LT(s["slice_correction"]["rms_after_mm"].get<double>(), 0.1);

  // --exact: the paper's interpolation, every landmark met.
  const fs::path exact = test::tempDir("fit-contours-exact");
  const auto re = test::runTagmesh("fit --contours " + (kData / "study/truth/contours.csv").string() + " --truth " +
                                   (kData / "study/truth/surface_f00.vtp").string() + " --exact --no-fem -o " +
                                   exact.string());
  ASSERT_EQ(re.exitCode, 0) << re.err;
  const auto se = readJson(exact / "summary.json");
  EXPECT_LE(se["landmark_residual_mm"]["max"].get<double>(), 0.1);
  EXPECT_GE(se["landmark_weight"].get<double>(), 10.0); // 100, or 30 and 10 where a landmark triangle is a sliver
  EXPECT_FALSE(se.contains("slice_correction"));
  const auto both = test::runTagmesh("fit --contours " + (kData / "study/truth/contours.csv").string() +
                                     " --exact --landmark-weight 3 --no-fem -o " + (exact / "x").string());
  EXPECT_EQ(both.exitCode, 2);
  EXPECT_NE(both.err.find("--exact"), std::string::npos) << both.err;
}

TEST(FitCommand, DemoSegmentsAndFitsExampleData)
{
  // The whole pipeline from the images: the acceptance figures of the demo.
  const fs::path out = test::tempDir("demo");
  const auto r = test::runTagmesh("demo -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto s = readJson(out / "summary.json");
  EXPECT_LE(s["distance_to_truth_mm"]["mean"].get<double>(), 0.7);
  EXPECT_LE(s["distance_to_truth_mm"]["hausdorff"].get<double>(), 3.0);
  EXPECT_LE(s["landmark_residual_mm"]["mean"].get<double>(), 0.3); // soft: measured 0.16
  EXPECT_LE(s["landmark_residual_mm"]["max"].get<double>(), 2.0);  // measured 1.39
  EXPECT_GE(s["quality"]["mean"].get<double>(), 0.9);
  EXPECT_GE(s["quality"]["min"].get<double>(), 0.2); // measured 0.62 (0.009 before the sliver relaxation)
  EXPECT_GT(s["quality"]["mean"].get<double>(), s["tps"]["quality"]["mean"].get<double>());
  EXPECT_EQ(s["folds"]["fitted"]["self_intersecting_triangles"], 0); // 6 before the fold check
  // The base-plane limit held part of the base rim, the landmarks slid, the cuts by the slice
  // planes were pulled towards the contours (soft landmarks let the surface smooth what the
  // segmentation's contours disagree on: measured 0.13 mm from them, TPS 0.09), and the fit is
  // closer to the truth than TPS (measured 0.263 / 1.84 mm against 0.315 / 2.41 mm; 0.299 /
  // 2.30 mm with landmarks interpolated).
  EXPECT_GT(s["base_limited_vertices"].get<int>(), 0);
  EXPECT_GT(s["landmark_slide_mm"].get<double>(), 0.05);
  EXPECT_GT(s["contour_points"].get<int>(), 1000);
  EXPECT_LT(s["contour_distance_mm"]["mean"].get<double>(), 0.2);
  EXPECT_LT(s["distance_to_truth_mm"]["mean"].get<double>(), s["tps"]["distance_to_truth_mm"]["mean"].get<double>());
  EXPECT_LT(s["distance_to_truth_mm"]["hausdorff"].get<double>(), s["tps"]["distance_to_truth_mm"]["hausdorff"].get<double>());
  EXPECT_TRUE(fs::exists(out / "contours.csv"));
  EXPECT_TRUE(fs::exists(out / "markers.vtp"));
  EXPECT_TRUE(fs::exists(out / "slices/SA04_f00.png"));
  EXPECT_TRUE(fs::exists(out / "slices/LA01_f07.png"));
  // FEM export: valid tetrahedra of about the true myocardial volume (141.2 mL), every marker
  // row embedded or reported.
  const auto& fem = s["fem"];
  EXPECT_EQ(fem["inverted"], 0);
  EXPECT_GE(fem["min_dihedral_deg"].get<double>(), 4.0); // no degenerate slivers (measured 5.5)
  EXPECT_NEAR(fem["volume_ml"].get<double>(), 141.2, 0.05 * 141.2);
  for (const char* surface : {"endo", "epi", "base"})
    EXPECT_GT(fem["surface_facets"][surface].get<int>(), 100) << surface;
  const auto& m = fem["markers"];
  EXPECT_EQ(m["rows"].get<std::size_t>(), readMarkers(out / "markers.csv").size());
  EXPECT_EQ(m["rows_without_ed_position"], 0);
  EXPECT_GE(m["grid_ids"].get<int>() - m["grid_outside_tets"].get<int>(), 0.8 * m["grid_ids"].get<int>());
  EXPECT_TRUE(fs::exists(out / "myocardium.vtu"));
  EXPECT_TRUE(fs::exists(out / "myocardium.feb"));
  EXPECT_TRUE(fs::exists(out / "markers_fem.csv"));
  EXPECT_TRUE(fs::exists(out / "markers_fem.vtp"));

  // Denser sampling puts SA and LA samples a fraction of a millimetre apart where the contours
  // cross: the contradicting ones are left out and listed, and no slide brings two landmarks
  // that close, so the fit stays free of spikes (before: Hausdorff 8.7 mm).
  const fs::path dense = test::tempDir("demo-dense");
  const auto rd = test::runTagmesh("fit --contours " + (out / "contours.csv").string() + " --truth " +
                                   (kData / "study/truth/surface_f00.vtp").string() +
                                   " --sa-points 20 --la-points 24 --no-fem -o " + dense.string());
  ASSERT_EQ(rd.exitCode, 0) << rd.err;
  const auto sd = readJson(dense / "summary.json");
  EXPECT_GT(sd["landmarks_left_out"].size(), 0u);
  EXPECT_LE(sd["distance_to_truth_mm"]["hausdorff"].get<double>(), 3.0);
  EXPECT_LE(sd["landmark_residual_mm"]["max"].get<double>(), 2.0);
}

TEST(FitCommand, TheOriginalMethodsModelIsFittedWithItsRotationsReestimated)
{
  // LV_boundary.vtk is far from ExampleData's shape: after the global similarity its
  // landmarks lie 4 mm (median, up to 12 mm) from their targets. One estimate of LSD's
  // rotations shears it into a seam of 24 turned-over triangles; re-estimated twice, it is
  // fold-free (measured 0.635 / 6.42 mm from the truth, radius ratio min 0.271; refused
  // before). Interpolated (--exact), or without sliding and base limit, it still folds at
  // every weight: the fit says so in one line and writes nothing.
  const fs::path paper = fs::path(TAGMESH_SHARED_DATA_DIR) / "LV_boundary.vtk";
  if (!fs::exists(paper))
    GTEST_SKIP() << paper << " is absent (../shared/data is not part of a user's clone)";
  const std::string contours = (kData / "study/truth/contours.csv").string();
  const fs::path fitted = test::tempDir("fit-lv-boundary-soft");
  const auto rf = test::runTagmesh("fit --contours " + contours + " --model " + paper.string() + " --truth " +
                                   (kData / "study/truth/surface_f00.vtp").string() + " --no-fem -o " + fitted.string());
  ASSERT_EQ(rf.exitCode, 0) << rf.err;
  const auto s = readJson(fitted / "summary.json");
  const auto& attempts = s["folds"]["attempts"];
  EXPECT_EQ(attempts[0]["lsd_rotation_iterations"], 0);
  EXPECT_NE(attempts[0]["problem"].get<std::string>().find("flipped"), std::string::npos);
  EXPECT_EQ(attempts.back()["lsd_rotation_iterations"], 2);
  EXPECT_EQ(s["folds"]["fitted"]["flipped_triangles"], 0);
  EXPECT_EQ(s["folds"]["fitted"]["self_intersecting_triangles"], 0);
  EXPECT_GE(s["quality"]["min"].get<double>(), 0.25);
  EXPECT_GE(s["quality"]["mean"].get<double>(), 0.92);
  EXPECT_LE(s["distance_to_truth_mm"]["mean"].get<double>(), 0.8);
  EXPECT_LE(s["distance_to_truth_mm"]["hausdorff"].get<double>(), 8.0);
  for (const std::string options : {" --exact", " --no-base-limit --no-sliding"}) {
    const fs::path lvb = test::tempDir("fit-lv-boundary");
    const auto rl = test::runTagmesh("fit --contours " + contours + " --model " + paper.string() + options +
                                     " --no-fem -o " + lvb.string());
    EXPECT_EQ(rl.exitCode, 2) << options;
    EXPECT_NE(rl.err.find("fold-free"), std::string::npos) << rl.err;
    EXPECT_NE(rl.err.find("rotations re-estimated"), std::string::npos) << rl.err;
    EXPECT_EQ(std::count(rl.err.begin(), rl.err.end(), '\n'), 1) << rl.err;
    EXPECT_FALSE(fs::exists(lvb)) << options;
  }
}

TEST(FitCommand, FailureInALateStageLeavesNoOutput)
{
  // Contours read and model read fine; landmark pairing fails (the model is a closed box with
  // no cavity): the output folder must not appear.
  const fs::path dir = test::tempDir("fit-late-failure");
  fs::create_directories(dir);
  TriangleMesh box;
  box.V.resize(8, 3);
  box.V << 0, 0, 0, 50, 0, 0, 50, 50, 0, 0, 50, 0, 0, 0, 90, 50, 0, 90, 50, 50, 90, 0, 50, 90;
  box.F.resize(12, 3);
  box.F << 0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7;
  writeTriangleMesh(box, dir / "box.vtp");
  const fs::path out = dir / "out";
  const auto r = test::runTagmesh("fit --contours " + (kData / "study/truth/contours.csv").string() + " --model " +
                                  (dir / "box.vtp").string() + " -o " + out.string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("model"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
  const auto both = test::runTagmesh("fit " + (kData / "study").string() + " --contours x.csv -o " + out.string());
  EXPECT_EQ(both.exitCode, 2);
  EXPECT_NE(both.err.find("either a study or --contours"), std::string::npos) << both.err;
}

TEST(FitCommand, ContoursFromAnotherToolWithAMapping)
{
  // A tab-separated table with its own column names and label values, as another
  // segmentation tool writes it, read through a JSON mapping.
  const fs::path dir = test::tempDir("fit-foreign");
  fs::create_directories(dir);
  {
    std::ofstream t(dir / "contours.tsv");
    t << "Series\tContour\tX_mm\tY_mm\tZ_mm\n";
    std::ifstream in(kData / "study/truth/contours.csv");
    std::string line;
    std::getline(in, line); // slice,frame,label,index,x,y,z,u,v
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string c; std::getline(ss, c, ',');)
        f.push_back(c);
      if (f.at(1) == "0")
        t << f[0] << "\t" << (f[2] == "endo" ? "LV Endo" : "LV Epi") << "\t" << f[4] << "\t" << f[5] << "\t" << f[6] << "\n";
    }
    std::ofstream m(dir / "mapping.json");
    m << R"({"columns": {"x": "X_mm", "y": "Y_mm", "z": "Z_mm", "slice": "Series", "label": "Contour"},
             "labels": {"LV Endo": "endo", "LV Epi": "epi"}})";
  }
  const fs::path out = dir / "out";
  const auto r = test::runTagmesh("fit --contours " + (dir / "contours.tsv").string() + " --mapping " +
                                  (dir / "mapping.json").string() + " --no-fem -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto s = readJson(out / "summary.json");
  EXPECT_EQ(s["landmarks"], 7 * 2 * 16 + 2 * 2 * 12);
  EXPECT_LE(s["landmark_residual_mm"]["max"].get<double>(), 2.0);
  const auto bad = test::runTagmesh("fit --contours " + (dir / "contours.tsv").string() + " --no-fem -o " +
                                    (dir / "out2").string());
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("missing column 'x'"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "out2"));
}

// Determinism: two runs of `fit` on the same study write the same bytes, file for file, except
// the wall-clock stage times (summary.json "seconds", report.html's stage-times table).
TEST(FitCommand, TwiceGivesByteIdenticalOutputs)
{
  const fs::path a = test::tempDir("fit-twice-a"), b = test::tempDir("fit-twice-b");
  for (const fs::path& out : {a, b}) {
    const auto r = test::runTagmesh("fit " + (test::exampleData() / "study").string() + " -o " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  auto withoutTimes = [](const fs::path& f, std::string s) {
    if (f.filename() == "summary.json") {
      auto j = nlohmann::json::parse(s);
      j.erase("seconds");
      return j.dump();
    }
    if (f.filename() == "report.html") {
      const auto from = s.find("<table id=\"stage-times\">");
      const auto to = s.find("</table>", from);
      if (from != std::string::npos && to != std::string::npos)
        s.erase(from, to - from);
    }
    return s;
  };
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file())
      continue;
    const fs::path rel = fs::relative(e.path(), a);
    ASSERT_TRUE(fs::exists(b / rel)) << rel;
    const std::string x = withoutTimes(rel, readText(e.path())), y = withoutTimes(rel, readText(b / rel));
    if (x != y) {
      const auto at = std::mismatch(x.begin(), x.end(), y.begin(), y.end()).first - x.begin();
      ADD_FAILURE() << rel << " differs from byte " << at << ": '" << x.substr(at, 60) << "' vs '" << y.substr(at, 60)
                    << "'";
    }
    ++files;
  }
  std::size_t inB = 0;
  for (const auto& e : fs::recursive_directory_iterator(b))
    inB += e.is_regular_file();
  EXPECT_EQ(inB, static_cast<std::size_t>(files));
  EXPECT_GT(files, 20);
}

TEST(FitCommand, UnsureSlicesAreLeftOutOfTheFitAndNamed)
{
  // A small heart with every realism option, whose apical slice SA07 the segmentation is
  // unsure of (its epicardial area changes through the cycle as no wall does; Dice 0.91): the
  // fit leaves it out, says so in summary.json and the report, and pairs no landmark on it;
  // with --use-unsure-slices it is fitted, and marked used. (Seed 31's basal slice, unsure
  // at Dice 0.78-0.91 before the epicardium stopped crossing fat, is now sure at 0.91-0.98;
  // seed 39's SA07, unsure at 0.93 while its epicardial area jumped between frames, is sure
  // at 0.93 since tagged epicardia are weighed on their own edge scale.)
  const fs::path dir = test::tempDir("fit-unsure");
  ASSERT_EQ(test::runTagmesh("phantom --realism high --seed 23 --frames 4 --matrix 160 --pixel-size 1.8 -o " +
                             (dir / "study").string()).exitCode, 0);
  for (const bool use : {false, true}) {
    const fs::path out = dir / (use ? "with" : "without");
    const auto r = test::runTagmesh("fit " + (dir / "study").string() + " --no-fem -o " + out.string() +
                                    (use ? " --use-unsure-slices" : ""));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto s = readJson(out / "summary.json");
    std::vector<std::string> named;
    for (const auto& u : s["unsure_slices"]) {
      named.push_back(u["name"]);
      EXPECT_EQ(u["used"].get<bool>(), use) << u.dump();
    }
    EXPECT_EQ(named, (std::vector<std::string>{"SA07"}));
    int onIt = 0;
    for (const LandmarkPair& p : readLandmarks(out / "landmarks.csv"))
      onIt += p.slice == "SA07";
    if (use)
      EXPECT_GT(onIt, 0);
    else
      EXPECT_EQ(onIt, 0);
    const std::string html = readText(out / "report.html");
    EXPECT_NE(html.find("unsure slices"), std::string::npos);
    EXPECT_NE(html.find("SA07 frame 0 (ED) - unsure"), std::string::npos);
  }
}

TEST(FitCommand, CrossValidationLeavesEachShortAxisSliceOut)
{
  // ExampleData's true contours: every SA slice left out in turn lies close to the fit of the
  // others (measured 0.065 / 0.21 mm mean / p95; TPS 0.073 / 0.27; exact 0.046 / 0.15: on
  // contours without noise or shifts, interpolation is what serves best).
  const fs::path out = test::tempDir("fit-cross-validate");
  const std::string contours = (kData / "study/truth/contours.csv").string();
  const auto r = test::runTagmesh("fit --contours " + contours + " --cross-validate --no-fem -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto s = readJson(out / "summary.json");
  const auto& cv = s["cross_validation"];
  ASSERT_EQ(cv["slices"].size(), 7u);
  for (const auto& row : cv["slices"])
    for (const char* m : {"fit", "tps", "exact"}) {
      ASSERT_TRUE(row[m].contains("mean")) << row.dump();
      EXPECT_GT(row[m]["points"].get<int>(), 50) << row.dump();
      EXPECT_LE(row[m]["mean"].get<double>(), row[m]["p95"].get<double>());
      EXPECT_LE(row[m]["p95"].get<double>(), row[m]["max"].get<double>());
    }
  EXPECT_LE(cv["overall"]["fit"]["mean"].get<double>(), 0.15);
  EXPECT_LE(cv["overall"]["fit"]["p95"].get<double>(), 0.5);
  EXPECT_LE(cv["overall"]["fit"]["p95"].get<double>(), cv["overall"]["tps"]["p95"].get<double>());
  EXPECT_LE(cv["overall"]["exact"]["mean"].get<double>(), 0.1);
  EXPECT_NE(readText(out / "report.html").find("id=\"cross-validation\""), std::string::npos);

  // Two SA slices cannot lose one: refused in one line, nothing written.
  const fs::path dir = test::tempDir("fit-cross-validate-two");
  fs::create_directories(dir);
  std::vector<ContourPoint> two;
  for (const ContourPoint& p : readContours(contours))
    if (p.frame == 0 && (p.slice == "SA03" || p.slice == "SA05" || p.slice.rfind("LA", 0) == 0))
      two.push_back(p);
  writeContours(two, dir / "two.csv");
  const auto bad = test::runTagmesh("fit --contours " + (dir / "two.csv").string() + " --cross-validate --no-fem -o " +
                                    (dir / "out").string());
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("at least 3"), std::string::npos) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

namespace {

// ExampleData's true end-diastolic contours as a guide-point file and its SliceInfo file, as
// the cardiac-modelling tools write them: SA epicardia as a free-wall arc plus septal points
// (drawn the other way round, gaps at the insertions), RV rows to leave out, the apex, the
// mitral valve (the LA endocardia's base ends), time frames from 1.
struct GuidePointFiles {
  fs::path points, sliceInfo;
};

GuidePointFiles writeGuidePoints(const fs::path& dir, const std::string& extraRow = "", bool dropLastSlice = false,
                                 bool shortSliceInfo = false)
{
  fs::create_directories(dir);
  std::map<std::string, std::map<std::string, std::vector<Eigen::Vector3d>>> s;
  for (const ContourPoint& p : readContours(kData / "study/truth/contours.csv"))
    if (p.frame == 0)
      s[p.slice][p.label].push_back(p.x);
  GuidePointFiles f{dir / "GPFile.txt", dir / "SliceInfoFile.txt"};
  std::ofstream gp(f.points), info(f.sliceInfo);
  gp << "x\ty\tz\tcontour type\tframeID\tweight\ttime frame\n";
  auto row = [&](const Eigen::Vector3d& x, const std::string& type, int id) {
    gp << formatNumber(x.x(), 4) << "\t" << formatNumber(x.y(), 4) << "\t" << formatNumber(x.z(), 4) << "\t" << type
       << "\t" << id << "\t1.0\t1\n";
  };
  const Eigen::Vector3d saNormal = (s["SA07"]["endo"][0] - s["SA01"]["endo"][0]).normalized(); // towards the apex
  Eigen::Vector3d apex = Eigen::Vector3d::Zero();
  double farthest = -1e9;
  int id = 1000, written = 0;
  for (const auto& [slice, walls] : s) {
    if (++written > 2 && dropLastSlice)
      break;
    ++id;
    const bool sa = slice.rfind("SA", 0) == 0;
    std::vector<Eigen::Vector3d> all = walls.at("endo");
    all.insert(all.end(), walls.at("epi").begin(), walls.at("epi").end());
    Eigen::MatrixX3d P(static_cast<Eigen::Index>(all.size()), 3);
    for (std::size_t k = 0; k < all.size(); ++k)
      P.row(static_cast<Eigen::Index>(k)) = all[k].transpose();
    const Eigen::Vector3d c = P.colwise().mean().transpose();
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(P.rowwise() - c.transpose(), Eigen::ComputeThinV);
    const Eigen::Vector3d r = svd.matrixV().col(0), q = svd.matrixV().col(1);
    if (!(shortSliceInfo && written == 1)) // the SliceInfo file without the first image
      info << slice << "\tframeID:\t" << id << "\ttimeFrame\t1\tImagePositionPatient\t" << c.x() << "\t" << c.y() << "\t"
           << c.z() << "\tImageOrientationPatient\t" << r.x() << "\t" << r.y() << "\t" << r.z() << "\t" << q.x() << "\t"
           << q.y() << "\t" << q.z() << "\tPixelSpacing\t1.40625\t1.40625\tSliceThickness\t8\n";
    const std::string prefix = sa ? "SAX_" : "LAX_";
    for (const Eigen::Vector3d& x : walls.at("endo"))
      row(x, prefix + "LV_ENDOCARDIAL", id);
    const std::vector<Eigen::Vector3d>& epi = walls.at("epi");
    if (sa) {
      // Free wall: 60 % of the loop; 2-point gaps; the septum drawn backwards.
      const std::size_t n = epi.size(), arc = 6 * n / 10;
      for (std::size_t k = 0; k < arc; ++k)
        row(epi[k], "SAX_LV_EPICARDIAL", id);
      for (std::size_t k = n - 3; k > arc + 1; --k)
        row(epi[k], "SAX_RV_SEPTUM", id);
      row(epi[0] + 30 * (epi[0] - c).normalized(), "SAX_RV_FREEWALL", id);
    } else {
      for (const Eigen::Vector3d& x : epi) {
        row(x, "LAX_LV_EPICARDIAL", id);
        if (x.dot(saNormal) > farthest) {
          farthest = x.dot(saNormal);
          apex = x;
        }
      }
      row(walls.at("endo").front(), "MITRAL_VALVE", id);
      row(walls.at("endo").back(), "MITRAL_VALVE", id);
    }
  }
  row(apex, "APEX_POINT", id);
  gp << extraRow;
  return f;
}

} // namespace

TEST(FitCommand, GuidePointFilesOfTheModellingTools)
{
  const fs::path dir = test::tempDir("fit-guidepoints");
  const GuidePointFiles f = writeGuidePoints(dir);
  const std::string fit = "fit --no-fem --format guidepoints --contours " + f.points.string() + " --slice-info " +
                          f.sliceInfo.string() + " --truth " + (kData / "study/truth/surface_f00.vtp").string();
  const auto r = test::runTagmesh(fit + " -o " + (dir / "out").string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto s = readJson(dir / "out/summary.json");
  EXPECT_EQ(s["frame"], 1);
  EXPECT_TRUE(s["guide_points"]["apex_point"].get<bool>());
  EXPECT_EQ(s["guide_points"]["mitral_valve_points"], 4);
  EXPECT_EQ(s["guide_points"]["left_out_types"]["SAX_RV_FREEWALL"], 7);
  // 7 SA x 2 x 16 + 2 LA x 2 x 12, and the apex point.
  EXPECT_EQ(s["landmarks"].get<int>() + static_cast<int>(s["landmarks_left_out"].size()), 7 * 2 * 16 + 2 * 2 * 12 + 1);
  // As close to the truth as the same contours from contours.csv (measured 0.077 mm there).
  EXPECT_LE(s["distance_to_truth_mm"]["mean"].get<double>(), 0.15);
  EXPECT_LE(s["distance_to_truth_mm"]["hausdorff"].get<double>(), 3.0);
  EXPECT_EQ(s["folds"]["fitted"]["self_intersecting_triangles"], 0);

  // Bad files: one line, exit 2, nothing written.
  const std::vector<std::pair<GuidePointFiles, std::string>> bad = {
      {writeGuidePoints(dir / "unknown", "1\t2\t3\tSAX_LV_PAPILLARY\t1001\t1.0\t1\n"), "unknown contour type"},
      {writeGuidePoints(dir / "off", "500\t500\t500\tSAX_LV_ENDOCARDIAL\t1003\t1.0\t1\n"), "off image 1003's plane"},
      {writeGuidePoints(dir / "weight", "1\t2\t3\tSAX_LV_ENDOCARDIAL\t1001\t0\t1\n"), "is not a weight"},
      {writeGuidePoints(dir / "two", "", true), "at least 3"},
      {writeGuidePoints(dir / "info", "", false, true), "is not in"}};
  for (const auto& [files, message] : bad) {
    const fs::path out = files.points.parent_path() / "out";
    const auto rb = test::runTagmesh("fit --no-fem --format guidepoints --contours " + files.points.string() +
                                     " --slice-info " + files.sliceInfo.string() + " -o " + out.string());
    EXPECT_EQ(rb.exitCode, 2) << message;
    EXPECT_NE(rb.err.find(message), std::string::npos) << rb.err;
    EXPECT_EQ(std::count(rb.err.begin(), rb.err.end(), '\n'), 1) << rb.err;
    EXPECT_FALSE(fs::exists(out)) << message;
  }
  const auto noInfo = test::runTagmesh("fit --no-fem --format guidepoints --contours " + f.points.string() + " -o " +
                                       (dir / "x").string());
  EXPECT_EQ(noInfo.exitCode, 2);
  EXPECT_NE(noInfo.err.find("--slice-info"), std::string::npos) << noInfo.err;
}

TEST(FitCommand, PointWeightsLetADisagreeingSliceGo)
{
  // ExampleData's true contours with one mid SA slice moved 6 mm in its plane (a breath-hold
  // the correction is told not to see): given a weight of 0.05 in the table's weight column,
  // that slice pulls less, and the fit lies closer to the true surface than with weight 1.
  const fs::path dir = test::tempDir("fit-point-weights");
  fs::create_directories(dir);
  std::vector<ContourPoint> moved;
  for (const ContourPoint& p : readContours(kData / "study/truth/contours.csv"))
    if (p.frame == 0)
      moved.push_back(p);
  Eigen::MatrixX3d P(0, 3);
  for (const ContourPoint& p : moved)
    if (p.slice == "SA04") {
      P.conservativeResize(P.rows() + 1, 3);
      P.row(P.rows() - 1) = p.x.transpose();
    }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(P.rowwise() - P.colwise().mean(), Eigen::ComputeThinV);
  const Eigen::Vector3d inPlane = 6.0 * svd.matrixV().col(0); // 6 mm along the plane
  for (ContourPoint& p : moved)
    if (p.slice == "SA04")
      p.x += inPlane;
  writeContours(moved, dir / "equal.csv");
  for (ContourPoint& p : moved)
    if (p.slice == "SA04")
      p.weight = 0.05;
  writeContours(moved, dir / "weighted.csv");
  double mean[2] = {0, 0}, hausdorff[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const fs::path out = dir / (k ? "weighted" : "equal");
    const auto r = test::runTagmesh("fit --no-fem --no-slice-correction --contours " + (out.string() + ".csv") +
                                    " --truth " + (kData / "study/truth/surface_f00.vtp").string() + " -o " +
                                    out.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto s = readJson(out / "summary.json");
    mean[k] = s["distance_to_truth_mm"]["mean"];
    hausdorff[k] = s["distance_to_truth_mm"]["hausdorff"];
    for (const LandmarkPair& p : readLandmarks(out / "landmarks.csv"))
      EXPECT_NEAR(p.weight, k && p.slice == "SA04" ? 0.05 : 1.0, 1e-9) << p.slice;
  }
  // Measured: 0.227 mm with weight 1, 0.091 with 0.05 (the true contours: 0.075); the
  // Hausdorff distance (1.87 mm, at the base) is the true contours' own.
  EXPECT_LT(mean[1], 0.6 * mean[0]) << mean[0] << " " << mean[1];
  EXPECT_LT(mean[1], 0.15);
  EXPECT_LT(hausdorff[1], 2.5);
}

TEST(FitCommand, AShortAxisStackAloneIsPlacedByTheModelsRadiusProfile)
{
  // ExampleData's true end-diastolic SA contours without the LA views: all seven slices, and
  // the four basal ones (their largest cavity is mid-stack, which once turned the LV upside
  // down: 11.8 mm from the truth). The basal slice lies 8.0 mm below the true base; taking it
  // for the base fitted the whole stack 1.9 mm from the truth.
  const std::string header = "slice,frame,label,index,x,y,z,u,v\n";
  std::ifstream in(kData / "study/truth/contours.csv");
  std::string line, all = header, basal = header;
  std::getline(in, line);
  while (std::getline(in, line))
    if (line.rfind("SA", 0) == 0 && line.find(",0,") == 4) {
      all += line + "\n";
      if (line[3] <= '4')
        basal += line + "\n";
    }
  for (const auto& [name, text] : {std::pair{"all", all}, std::pair{"basal", basal}}) {
    SCOPED_TRACE(name);
    const fs::path dir = test::tempDir(std::string("fit-sa-only-") + name);
    fs::create_directories(dir);
    std::ofstream(dir / "contours.csv") << text;
    const auto r = test::runTagmesh("fit --contours " + (dir / "contours.csv").string() + " --truth " +
                                    (kData / "study/truth/surface_f00.vtp").string() + " --no-fem -o " +
                                    (dir / "out").string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto s = readJson(dir / "out/summary.json");
    EXPECT_NEAR(s["stack_placement"]["base_depth_mm"].get<double>(), 8.0, 2.0);
    EXPECT_LE(s["distance_to_truth_mm"]["mean"].get<double>(), 0.3); // measured 0.103 and 0.141
    EXPECT_LE(s["distance_to_truth_mm"]["hausdorff"].get<double>(), 3.0);
    EXPECT_EQ(s["folds"]["fitted"]["self_intersecting_triangles"], 0);
  }
}

TEST(FitCommand, AShortAxisStackAloneIsShiftedOntoItsCentreLine)
{
  // Breath-hold shifts of up to 5 mm and no LA view to cross the SA planes: the slices are
  // moved onto the straight line through their centres. Measured: the shifts' error 1.76 ->
  // 0.91 and 2.75 -> 0.72 mm, the fit 0.698 -> 0.618 mm, and 1.026 mm where the uncorrected
  // stack is refused as folding.
  for (const int seed : {41, 42}) {
    SCOPED_TRACE(seed);
    const fs::path dir = test::tempDir("fit-sa-only-shifted-" + std::to_string(seed));
    const auto p = test::runTagmesh("phantom --seed " + std::to_string(seed) +
                                    " --la-slices 0 --sa-slices 7 --frames 2 --misregistration 5 -o " +
                                    (dir / "study").string());
    ASSERT_EQ(p.exitCode, 0) << p.err;
    const std::string fit = "fit --no-fem --contours " + (dir / "study/truth/contours.csv").string() + " --truth " +
                            (dir / "study/truth/surface_f00.vtp").string() + " -o ";
    const auto r = test::runTagmesh(fit + (dir / "corrected").string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto s = readJson(dir / "corrected/summary.json");
    EXPECT_EQ(s["slice_correction"]["method"], "centre line");
    // Against the recorded shifts, less their mean (the heart's common position).
    const auto truth = readJson(dir / "study/truth/subject.json")["slice_shifts_mm"];
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& [slice, v] : truth.items())
      mean += Eigen::Vector3d(v[0], v[1], v[2]) / static_cast<double>(truth.size());
    double error = 0, size = 0;
    for (const auto& e : s["slice_correction"]["slices"]) {
      const auto& v = truth[e["slice"].get<std::string>()];
      const Eigen::Vector3d t = Eigen::Vector3d(v[0], v[1], v[2]) - mean;
      error += (Eigen::Vector3d(e["shift_mm"][0], e["shift_mm"][1], e["shift_mm"][2]) + t).norm();
      size += t.norm();
    }
    EXPECT_LT(error, 0.6 * size);
    const double mean_mm = s["distance_to_truth_mm"]["mean"].get<double>();
    EXPECT_LE(mean_mm, 1.2);
    const auto rn = test::runTagmesh(fit + (dir / "uncorrected").string() + " --no-slice-correction");
    if (rn.exitCode == 0)
      EXPECT_LT(mean_mm, readJson(dir / "uncorrected/summary.json")["distance_to_truth_mm"]["mean"].get<double>());
    else
      EXPECT_EQ(rn.exitCode, 2) << rn.err;
  }
}
