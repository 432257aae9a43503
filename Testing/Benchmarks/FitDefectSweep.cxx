// The fit on contours as experts and other tools hand them over: phantom subjects' true
// contours of end-diastole turned by the contour-defect generator (ContourDefects.h: slice
// shifts, noise, 2 px spacing, open SA epicardial arcs, LA pieces, cyclic order) and fitted
// with `tagmesh fit --contours`, scored against the true surface, beside the TPS baseline and
// any other fit options given. Not a test (one fit per subject and configuration); prints a
// row per subject and configuration, and the medians, and writes defects.csv.
//
//   TagMeshFitDefectSweep [--tagmesh EXE] [--work DIR] [--seeds N] [--from S] [--max-shift MM]
//                         [--noise PX] [--drop-slices N] [--no-epi-arcs] [--no-la-gaps] [--wide-la-gaps]
//                         [--no-cyclic-shift] [--clean] [--config NAME=OPTIONS]...
// --clean fits the true contours as they are (no defect); each --config is another fit of the
// same defected contours with extra `tagmesh fit` options ("exact=--exact").
#include "ChildProcess.h"

#include "tagmesh/phantom/ContourDefects.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/StudyManifest.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

namespace fs = std::filesystem;
using namespace tagmesh;
using namespace tagmesh::sweep;

namespace {

struct Config {
  std::string name;
  std::vector<std::string> options;
};

struct Settings {
  std::string tagmesh = TAGMESH_EXE;
  fs::path work = fs::temp_directory_path() / "tagmesh-fit-defects";
  int seeds = 10, from = 1;
  double maxShift = 5;
  bool clean = false;
  phantom::ContourDefectOptions defects;
  std::vector<Config> configs = {{"ours", {}}};
};

struct Row {
  int seed = 0;
  std::string config, failure;
  double mean = NAN, hausdorff = NAN, qMean = NAN, qMin = NAN;
  int selfIntersecting = -1;
  double tpsMean = NAN, tpsHausdorff = NAN, tpsQMean = NAN, tpsQMin = NAN;
  int tpsSelfIntersecting = -1;
  double weight = NAN, maxShift = 0;
  /// With --cross-validate: held-out slices' contours to the fit, TPS and the exact fit (mean, p95).
  double cvMean[3] = {NAN, NAN, NAN}, cvP95[3] = {NAN, NAN, NAN};
  /// The floor no fit can beat: the defected SA points, their true shift taken out, to the true
  /// contour of their slice (in-plane; mean, p95).
  double floorMean = NAN, floorP95 = NAN;
};

double segmentDistance(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((x - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * d - x).norm();
}

/// Mean and p95 distance of the defected SA points (true shift removed) to their true contours.
std::pair<double, double> noiseFloor(const std::vector<ContourPoint>& truth, const phantom::DefectedContours& d,
                                     const std::map<std::string, SliceRole>& roles)
{
  std::map<std::pair<std::string, std::string>, std::vector<Eigen::Vector3d>> loops;
  for (const ContourPoint& c : truth)
    if (c.frame == 0 && roles.at(c.slice) == SliceRole::SA)
      loops[{c.slice, c.label}].push_back(c.x); // rows of the truth come in contour order
  std::vector<double> dist;
  for (const ContourPoint& p : d.points) {
    const auto it = loops.find({p.slice, p.label});
    if (it == loops.end() || it->second.size() < 3)
      continue;
    const Eigen::Vector3d x = p.x - d.shifts.at(p.slice);
    const auto& L = it->second;
    double best = 1e300;
    for (std::size_t k = 0; k < L.size(); ++k)
      best = std::min(best, segmentDistance(x, L[k], L[(k + 1) % L.size()]));
    dist.push_back(best);
  }
  if (dist.empty())
    return {NAN, NAN};
  double sum = 0;
  for (double v : dist)
    sum += v;
  std::sort(dist.begin(), dist.end());
  return {sum / dist.size(), dist[static_cast<std::size_t>(0.95 * (dist.size() - 1))]};
}

const char* const kCvMethods[3] = {"fit", "tps", "exact"};

std::vector<std::string> split(const std::string& s)
{
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;)
    out.push_back(w);
  return out;
}

Settings parse(int argc, char** argv)
{
  Settings s;
  bool configured = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--tagmesh")
      s.tagmesh = value();
    else if (a == "--work")
      s.work = value();
    else if (a == "--seeds")
      s.seeds = std::stoi(value());
    else if (a == "--from")
      s.from = std::stoi(value());
    else if (a == "--max-shift")
      s.maxShift = std::stod(value());
    else if (a == "--noise")
      s.defects.noisePx = std::stod(value());
    else if (a == "--drop-slices")
      s.defects.dropSlices = std::stoi(value());
    else if (a == "--no-epi-arcs")
      s.defects.openEpiArcs = false;
    else if (a == "--no-la-gaps")
      s.defects.laGaps = false;
    else if (a == "--wide-la-gaps")
      s.defects.wideLaGaps = true;
    else if (a == "--no-cyclic-shift")
      s.defects.cyclicShift = false;
    else if (a == "--clean")
      s.clean = true;
    else if (a == "--config") {
      const std::string v = value();
      const auto eq = v.find('=');
      if (!configured)
        s.configs.clear();
      configured = true;
      s.configs.push_back({v.substr(0, eq), eq == std::string::npos ? std::vector<std::string>{} : split(v.substr(eq + 1))});
    } else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      std::exit(2);
    }
  }
  return s;
}

bool run(const Settings& s, std::vector<std::string> args, const fs::path& log, std::string& failure)
{
  args.insert(args.begin(), s.tagmesh);
  args.push_back("--quiet");
  const ChildResult c = runChild(args, 600, log);
  if (c.exitCode == 0)
    return true;
  failure = describeEnd(c) + ": " + (c.stderrLines.empty() ? "" : c.stderrLines.back());
  return false;
}

void score(const fs::path& summary, Row& r)
{
  std::ifstream in(summary);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded())
    return;
  r.mean = j["distance_to_truth_mm"]["mean"];
  r.hausdorff = j["distance_to_truth_mm"]["hausdorff"];
  r.qMean = j["quality"]["mean"];
  r.qMin = j["quality"]["min"];
  r.selfIntersecting = j["folds"]["fitted"]["self_intersecting_triangles"];
  r.weight = j.value("landmark_weight", NAN);
  r.tpsMean = j["tps"]["distance_to_truth_mm"]["mean"];
  r.tpsHausdorff = j["tps"]["distance_to_truth_mm"]["hausdorff"];
  r.tpsQMean = j["tps"]["quality"]["mean"];
  r.tpsQMin = j["tps"]["quality"]["min"];
  r.tpsSelfIntersecting = j["tps"]["folds"]["self_intersecting_triangles"];
  if (j.contains("cross_validation"))
    for (int m = 0; m < 3; ++m) {
      const auto& o = j["cross_validation"]["overall"][kCvMethods[m]];
      if (o.contains("mean")) {
        r.cvMean[m] = o["mean"];
        r.cvP95[m] = o["p95"];
      }
    }
}

std::vector<Row> runSubject(const Settings& s, int seed)
{
  const fs::path dir = s.work / ("s" + std::to_string(seed));
  fs::create_directories(dir);
  std::vector<Row> rows;
  std::string failure;
  // Every subject its own shape; two or three LA views, six to nine SA slices.
  const std::vector<std::string> phantom = {"phantom", "-o", (dir / "study").string(), "--seed", std::to_string(seed),
                                            "--frames", "2", "--no-tags", "--sa-slices", std::to_string(6 + seed % 4),
                                            "--la-slices", std::to_string(2 + seed % 2)};
  if (!run(s, phantom, dir / "phantom", failure)) {
    rows.push_back({seed, "phantom", failure});
    return rows;
  }
  const StudyManifest m = readStudyManifest(dir / "study/study.json");
  std::map<std::string, SliceRole> roles;
  for (const StudySlice& sl : m.slices)
    roles[sl.name] = sl.role;
  const std::vector<ContourPoint> truth = readContours(dir / "study/truth/contours.csv");
  phantom::ContourDefectOptions o = s.defects;
  o.seed = static_cast<std::uint64_t>(seed);
  o.maxShiftMm = s.maxShift;
  std::vector<ContourPoint> given;
  double maxShift = 0;
  std::pair<double, double> floor{NAN, NAN};
  if (s.clean) {
    for (const ContourPoint& c : truth)
      if (c.frame == 0)
        given.push_back(c);
  } else {
    const phantom::DefectedContours d = phantom::applyContourDefects(truth, 0, roles, o);
    given = d.points;
    floor = noiseFloor(truth, d, roles);
    CsvTable t({"slice", "shift_x", "shift_y", "shift_z", "shift_mm"});
    for (const auto& [slice, v] : d.shifts) {
      t.addRow({slice, formatNumber(v.x(), 3), formatNumber(v.y(), 3), formatNumber(v.z(), 3), formatNumber(v.norm(), 3)});
      maxShift = std::max(maxShift, v.norm());
    }
    t.write(dir / "true_shifts.csv");
  }
  writeContours(given, dir / "contours.csv");
  for (const Config& c : s.configs) {
    Row r{seed, c.name};
    r.maxShift = maxShift;
    std::tie(r.floorMean, r.floorP95) = floor;
    std::vector<std::string> fit = {"fit", "--contours", (dir / "contours.csv").string(), "-o", (dir / c.name).string(),
                                    "--no-fem", "--truth", (dir / "study/truth/surface_f00.vtp").string()};
    fit.insert(fit.end(), c.options.begin(), c.options.end());
    if (run(s, fit, dir / c.name, r.failure))
      score(dir / c.name / "summary.json", r);
    rows.push_back(r);
  }
  return rows;
}

double median(std::vector<double> v)
{
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty())
    return NAN;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double worst(const std::vector<double>& v, bool largest)
{
  double w = NAN;
  for (double x : v)
    if (std::isfinite(x))
      w = std::isfinite(w) ? (largest ? std::max(w, x) : std::min(w, x)) : x;
  return w;
}

} // namespace

int main(int argc, char** argv)
{
  const Settings s = parse(argc, argv);
  std::vector<Row> rows;
  std::printf("%-5s %-10s %7s %7s %6s %6s %4s | %7s %7s %6s %6s %4s | %6s %s\n", "seed", "config", "mean", "hausd",
              "qmean", "qmin", "SI", "tps", "hausd", "qmean", "qmin", "SI", "weight", "failure");
  for (int k = 0; k < s.seeds; ++k)
    for (const Row& r : runSubject(s, s.from + k)) {
      std::printf("%-5d %-10s %7.3f %7.2f %6.3f %6.3f %4d | %7.3f %7.2f %6.3f %6.3f %4d | %6.2f %s\n", r.seed,
                  r.config.c_str(), r.mean, r.hausdorff, r.qMean, r.qMin, r.selfIntersecting, r.tpsMean,
                  r.tpsHausdorff, r.tpsQMean, r.tpsQMin, r.tpsSelfIntersecting, r.weight, r.failure.c_str());
      std::fflush(stdout);
      rows.push_back(r);
    }
  CsvTable t({"seed", "config", "mean_mm", "hausdorff_mm", "quality_mean", "quality_min", "self_intersecting",
              "tps_mean_mm", "tps_hausdorff_mm", "tps_quality_mean", "tps_quality_min", "tps_self_intersecting",
              "landmark_weight", "max_shift_mm", "cv_fit_mean_mm", "cv_fit_p95_mm", "cv_tps_mean_mm", "cv_tps_p95_mm",
              "floor_mean_mm", "floor_p95_mm", "failure"});
  for (const Row& r : rows)
    t.addRow({std::to_string(r.seed), r.config, formatNumber(r.mean, 4), formatNumber(r.hausdorff, 3),
              formatNumber(r.qMean, 4), formatNumber(r.qMin, 4), std::to_string(r.selfIntersecting),
              formatNumber(r.tpsMean, 4), formatNumber(r.tpsHausdorff, 3), formatNumber(r.tpsQMean, 4),
              formatNumber(r.tpsQMin, 4), std::to_string(r.tpsSelfIntersecting), formatNumber(r.weight, 3),
              formatNumber(r.maxShift, 2), formatNumber(r.cvMean[0], 4), formatNumber(r.cvP95[0], 3),
              formatNumber(r.cvMean[1], 4), formatNumber(r.cvP95[1], 3), formatNumber(r.floorMean, 4),
              formatNumber(r.floorP95, 3), r.failure});
  t.write(s.work / "defects.csv");
  std::printf("\n%-10s %5s %8s %8s %8s %8s %8s %8s %6s\n", "config", "fits", "mean med", "mean max", "haus med",
              "haus max", "q mean", "q min", "SI>0");
  auto summary = [&](const std::string& name, bool tps) {
    std::vector<double> mean, haus, qm, qn;
    int fits = 0, si = 0;
    for (const Row& r : rows)
      if (r.config == (tps ? s.configs.front().name : name) && std::isfinite(r.mean)) {
        ++fits;
        mean.push_back(tps ? r.tpsMean : r.mean);
        haus.push_back(tps ? r.tpsHausdorff : r.hausdorff);
        qm.push_back(tps ? r.tpsQMean : r.qMean);
        qn.push_back(tps ? r.tpsQMin : r.qMin);
        si += (tps ? r.tpsSelfIntersecting : r.selfIntersecting) > 0;
      }
    std::printf("%-10s %5d %8.3f %8.3f %8.2f %8.2f %8.3f %8.3f %6d\n", name.c_str(), fits, median(mean),
                worst(mean, true), median(haus), worst(haus, true), median(qm), worst(qn, false), si);
  };
  for (const Config& c : s.configs)
    summary(c.name, false);
  summary("tps", true);
  // Leave-one-slice-out, where a configuration asked for it: medians over the subjects.
  for (const Config& c : s.configs) {
    std::vector<double> mean[3], p95[3], floorMean, floorP95;
    for (const Row& r : rows)
      if (r.config == c.name) {
        for (int m = 0; m < 3; ++m) {
          mean[m].push_back(r.cvMean[m]);
          p95[m].push_back(r.cvP95[m]);
        }
        floorMean.push_back(r.floorMean);
        floorP95.push_back(r.floorP95);
      }
    if (!std::isfinite(median(mean[0])))
      continue;
    std::printf("\nleave-one-slice-out, %s (median over subjects of mean / p95, mm):", c.name.c_str());
    for (int m = 0; m < 3; ++m)
      std::printf(" %s %.3f / %.2f (worst %.3f / %.2f);", kCvMethods[m], median(mean[m]), median(p95[m]),
                  worst(mean[m], true), worst(p95[m], true));
    std::printf(" the held-out contours themselves (true shifts out) to the true contours %.3f / %.2f (worst %.3f / %.2f)\n",
                median(floorMean), median(floorP95), worst(floorMean, true), worst(floorP95, true));
  }
  return 0;
}
