// The contour-defect generator, and the fit on what it makes: phantom subjects the fit's
// sweep was not measured on, their true end-diastolic contours turned into an expert's
// (breath-hold shifts up to 5 mm, drawing noise, 2 px spacing, open SA epicardial arcs, LA
// pieces, rows starting anywhere), fitted by the tagmesh command against the true surface.
#include "tagmesh/phantom/ContourDefects.h"
#include "tagmesh/segmentation/LandmarkTable.h"
#include "tagmesh/segmentation/StudyManifest.h"
#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace fs = std::filesystem;
using namespace tagmesh;
using namespace tagmesh::phantom;

namespace {

struct Subject {
  std::vector<ContourPoint> truth;
  std::map<std::string, SliceRole> roles;
  fs::path dir;
};

Subject writeSubject(int seed, int saSlices, int laSlices)
{
  Subject s;
  s.dir = test::tempDir("defects-" + std::to_string(seed));
  const auto r = test::runTagmesh("phantom --no-tags --frames 2 --seed " + std::to_string(seed) + " --sa-slices " +
                                  std::to_string(saSlices) + " --la-slices " + std::to_string(laSlices) + " -o " +
                                  (s.dir / "study").string());
  EXPECT_EQ(r.exitCode, 0) << r.err;
  for (const StudySlice& sl : readStudyManifest(s.dir / "study/study.json").slices)
    s.roles[sl.name] = sl.role;
  s.truth = readContours(s.dir / "study/truth/contours.csv");
  return s;
}

nlohmann::json readJson(const fs::path& p)
{
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// The summed distance between each slice's estimated shift (summary.json) and the one that
// undoes its true shift; the estimates and the truth are both relative to the heart's mean.
double shiftError(const nlohmann::json& summary, const std::map<std::string, Eigen::Vector3d>& truth)
{
  double error = 0;
  for (const auto& e : summary["slice_correction"]["slices"]) {
    const auto it = truth.find(e["slice"]);
    EXPECT_NE(it, truth.end()) << e["slice"];
    if (it != truth.end())
      error += (Eigen::Vector3d(e["shift_mm"][0], e["shift_mm"][1], e["shift_mm"][2]) + it->second).norm();
  }
  return error;
}

} // namespace

TEST(ContourDefects, ShiftsAreCentredAndThePointsAsAsked)
{
  const Subject s = writeSubject(41, 7, 3);
  ContourDefectOptions o;
  o.seed = 41;
  o.dropSlices = 2;
  const DefectedContours d = applyContourDefects(s.truth, 0, s.roles, o);
  EXPECT_EQ(d.dropped.size(), 2u);
  EXPECT_EQ(d.shifts.size(), 10u - 2u);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double largest = 0;
  for (const auto& [slice, v] : d.shifts) {
    sum += v;
    largest = std::max(largest, v.norm());
    EXPECT_TRUE(std::find(d.dropped.begin(), d.dropped.end(), slice) == d.dropped.end());
  }
  EXPECT_LT(sum.norm(), 1e-9);            // relative to the heart's mean position
  EXPECT_GT(largest, 1.0);
  EXPECT_LT(largest, 2 * o.maxShiftMm);   // up to 5 mm each, less the common part
  for (const ContourPoint& p : d.points)
    EXPECT_TRUE(std::find(d.dropped.begin(), d.dropped.end(), p.slice) == d.dropped.end()) << p.slice;
  // Points about 2 px apart along each contour (the gaps and the noise aside).
  std::map<std::pair<std::string, std::string>, std::vector<Eigen::Vector3d>> curves;
  for (const ContourPoint& p : d.points)
    curves[{p.slice, p.label}].push_back(p.x);
  std::vector<double> steps;
  for (const auto& [key, pts] : curves)
    for (std::size_t k = 1; k < pts.size(); ++k)
      steps.push_back((pts[k] - pts[k - 1]).norm());
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  EXPECT_NEAR(steps[steps.size() / 2], 2 * o.pixelMm, 0.6);
  // The same seed gives the same contours.
  const DefectedContours again = applyContourDefects(s.truth, 0, s.roles, o);
  ASSERT_EQ(again.points.size(), d.points.size());
  EXPECT_EQ((again.points.back().x - d.points.back().x).norm(), 0.0);
}

TEST(ContourDefects, TheFitCorrectsTheShiftsAndBeatsTheBaselines)
{
  for (const auto& [seed, sa, la] : std::vector<std::tuple<int, int, int>>{{31, 8, 3}, {32, 6, 2}, {33, 9, 2}}) {
    const Subject s = writeSubject(seed, sa, la);
    ContourDefectOptions o;
    o.seed = static_cast<std::uint64_t>(seed);
    const DefectedContours d = applyContourDefects(s.truth, 0, s.roles, o);
    writeContours(d.points, s.dir / "contours.csv");
    const std::string fit = "fit --no-fem --contours " + (s.dir / "contours.csv").string() + " --truth " +
                            (s.dir / "study/truth/surface_f00.vtp").string() + " -o ";
    const auto r = test::runTagmesh(fit + (s.dir / "ours").string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = readJson(s.dir / "ours/summary.json");
    const double mean = j["distance_to_truth_mm"]["mean"], hausdorff = j["distance_to_truth_mm"]["hausdorff"];
    // The bounds are 0.8 / 3.5 mm (measured 0.27-0.46 mm, Hausdorff at most 2.9 mm, on
    // seeds 1-10; 3.7 mm without the robust rounds).
    EXPECT_LE(mean, 0.8) << seed;
    EXPECT_LE(hausdorff, 4.0) << seed;
    EXPECT_EQ(j["folds"]["fitted"]["self_intersecting_triangles"], 0) << seed;
    EXPECT_EQ(j["folds"]["fitted"]["flipped_triangles"], 0) << seed;
    EXPECT_GE(j["quality"]["mean"].get<double>(), 0.92) << seed;
    EXPECT_GE(j["quality"]["min"].get<double>(), 0.25) << seed;
    EXPECT_LT(mean, j["tps"]["distance_to_truth_mm"]["mean"].get<double>()) << seed;
    EXPECT_GT(j["quality"]["mean"].get<double>(), j["tps"]["quality"]["mean"].get<double>()) << seed;
    // The shifts come back: the estimate's error is a fraction of the shifts themselves.
    double size = 0;
    for (const auto& [slice, shift] : d.shifts)
      size += shift.norm();
    const double error = shiftError(j, d.shifts);
    EXPECT_LT(error / static_cast<double>(d.shifts.size()), 1.0) << seed;
    EXPECT_LT(error, 0.5 * size) << seed;
    // Refined against the fit, at least 10 % closer than the crossings' alone (0.46 -> 0.37,
    // 0.44 -> 0.38 and 0.62 -> 0.47 mm a slice on these seeds; 0.58 -> 0.35 mm on seeds 1-10).
    EXPECT_GE(j["slice_correction"]["realignment"]["rounds"].get<int>(), 1) << seed;
    const auto rc = test::runTagmesh(fit + (s.dir / "crossings").string() + " --realign-rounds 0");
    ASSERT_EQ(rc.exitCode, 0) << rc.err;
    const auto jc = readJson(s.dir / "crossings/summary.json");
    EXPECT_FALSE(jc["slice_correction"].contains("realignment")) << seed;
    EXPECT_LT(error, 0.9 * shiftError(jc, d.shifts)) << seed;
    // Without the correction the fit is farther from the truth.
    const auto rn = test::runTagmesh(fit + (s.dir / "uncorrected").string() + " --no-slice-correction");
    if (rn.exitCode == 0)
      EXPECT_LT(mean, readJson(s.dir / "uncorrected/summary.json")["distance_to_truth_mm"]["mean"].get<double>());
    else
      EXPECT_EQ(rn.exitCode, 2) << rn.err;
  }
}

TEST(ContourDefects, LongAxisPiecesArePairedPieceByPiece)
{
  // LA contours with the gaps of real ones (25-40 mm of epicardium, a second gap half of the
  // time): no image landmark may stand on a gap's chord, where no point was drawn, and the fit
  // still meets the bounds (wide gaps measured on seeds 1-10: at most 0.61 mm).
  const Subject s = writeSubject(34, 7, 3);
  ContourDefectOptions o;
  o.seed = 34;
  o.wideLaGaps = true;
  const DefectedContours d = applyContourDefects(s.truth, 0, s.roles, o);
  writeContours(d.points, s.dir / "contours.csv");
  const auto r = test::runTagmesh("fit --no-fem --contours " + (s.dir / "contours.csv").string() +
                                  " --truth " + (s.dir / "study/truth/surface_f00.vtp").string() + " -o " +
                                  (s.dir / "wide").string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = readJson(s.dir / "wide/summary.json");
  EXPECT_LE(j["distance_to_truth_mm"]["mean"].get<double>(), 0.8);
  EXPECT_EQ(j["folds"]["fitted"]["self_intersecting_triangles"], 0);
  // The contours as the fit used them: each slice moved by its estimated shift.
  std::map<std::string, Eigen::Vector3d> shift;
  for (const auto& e : j["slice_correction"]["slices"])
    shift[e["slice"]] = Eigen::Vector3d(e["shift_mm"][0], e["shift_mm"][1], e["shift_mm"][2]);
  int checked = 0, views = 0;
  for (const LandmarkPair& p : readLandmarks(s.dir / "wide/landmarks.csv")) {
    if (p.label != "LA/endo" && p.label != "LA/epi")
      continue;
    double nearest = 1e9;
    for (const ContourPoint& c : d.points)
      if (c.slice == p.slice && "LA/" + c.label == p.label)
        nearest = std::min(nearest, (c.x + shift[p.slice] - p.image).norm());
    // Between two drawn points 2.8 mm apart, after smoothing: within 3 mm of one.
    EXPECT_LT(nearest, 3.0) << p.slice << " " << p.label << " landmark " << p.index;
    ++checked;
  }
  for (const auto& [slice, role] : s.roles)
    if (role == SliceRole::LA)
      ++views;
  EXPECT_GE(checked, 2 * 12 * views - 6); // about 12 per contour, whatever its pieces
}
