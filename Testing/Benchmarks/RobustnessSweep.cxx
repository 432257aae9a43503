// The robustness sweep: `tagmesh phantom`, `segment` and `fit` (on the segmentation's
// contours) as a user runs them, on seeded phantom variants (SweepVariant.h). Every run must
// succeed or be refused with exit 2 and one line; an exit 1, a signal or a hang is a fault.
// Prints a row per variant and tables per option group (the runs; the SA slices' Dice against
// their confidence), writes sweep.csv and slices.csv, and exits 1 when any run faulted. Not a test (hundreds of studies); the ctest subset runs `--quick --only K`.
//
//   TagMeshRobustnessSweep [--tagmesh EXE] [--work DIR] [--runs N] [--from K] [--only K]
//                          [--quick] [--jobs J] [--timeout S] [--sweep-seed S] [--keep]
//                          [--no-given-contours] [--cine]
// Each variant is also segmented with the truth's end-diastolic contours given as an expert's
// (--init-contours; not with --quick or --no-given-contours). --cine turns every variant into
// an untagged cine study (its other draws kept).
#include "ChildProcess.h"
#include "SweepScores.h"
#include "SweepVariant.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

namespace fs = std::filesystem;
using namespace tagmesh;
using namespace tagmesh::sweep;

namespace {

struct Settings {
  std::string tagmesh = TAGMESH_EXE;
  fs::path work = fs::temp_directory_path() / "tagmesh-sweep";
  int runs = 100, from = 0, only = -1, jobs = 1;
  double timeout = 600;
  std::uint64_t sweepSeed = 17;
  bool quick = false, keep = false, cine = false;
  bool givenContours = true; ///< also segment with the truth's ED contours given (not with --quick)
};

enum class Outcome { Ok, Refused, Fault, Skipped };

struct StageResult {
  Outcome outcome = Outcome::Skipped;
  std::string message; ///< the refusal's line, or what went wrong
  double seconds = 0;
};

struct SliceRow {
  std::string slice, weakest;
  double dice = NAN, confidence = NAN;
};

struct VariantResult {
  Variant variant;
  StageResult phantom, segment, fit, given;
  SegmentationScores scores;
  /// With the truth's ED contours given: the ES frame's smallest SA Dice, and how far (mm)
  /// the given contours moved at their frame.
  double givenEsDice = NAN, givenMovedMm = NAN;
  std::vector<SliceRow> slices; ///< SA slices the truth has: Dice and the segmentation's confidence
  double fitMeanMm = NAN, fitQualityMin = NAN;
};

bool faulted(const VariantResult& v)
{
  return v.phantom.outcome == Outcome::Fault || v.segment.outcome == Outcome::Fault ||
         v.fit.outcome == Outcome::Fault || v.given.outcome == Outcome::Fault;
}

StageResult runStage(const Settings& s, std::vector<std::string> args, const fs::path& log)
{
  args.insert(args.begin(), s.tagmesh);
  args.push_back("--quiet");
  const ChildResult c = runChild(args, s.timeout, log);
  StageResult r;
  r.seconds = c.seconds;
  const std::string last = c.stderrLines.empty() ? "" : c.stderrLines.back();
  if (c.exitCode == 0) {
    r.outcome = Outcome::Ok;
  } else if (c.exitCode == 2 && c.stderrLines.size() == 1) {
    r.outcome = Outcome::Refused;
    r.message = last;
  } else {
    r.outcome = Outcome::Fault;
    r.message = describeEnd(c) + ", " + std::to_string(c.stderrLines.size()) + " lines: " + last;
  }
  return r;
}

void scoreFit(const fs::path& summary, VariantResult& v)
{
  std::ifstream in(summary);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded())
    return;
  if (j.contains("distance_to_truth_mm"))
    v.fitMeanMm = j["distance_to_truth_mm"].value("mean", NAN);
  if (j.contains("quality"))
    v.fitQualityMin = j["quality"].value("min", NAN);
}

// Each scored SA slice with the confidence segmentation.json gives it (0 when it has none).
std::vector<SliceRow> sliceRows(const fs::path& segmentationJson, const SegmentationScores& scores)
{
  std::map<std::string, std::pair<double, std::string>> confidence;
  std::ifstream in(segmentationJson);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_discarded())
    for (const auto& sl : j.value("slices", nlohmann::json::array()))
      if (sl.contains("confidence"))
        confidence[sl["name"]] = {sl["confidence"]["value"].get<double>(), ""};
  if (!j.is_discarded())
    for (const auto& u : j.value("unsure_slices", nlohmann::json::array()))
      confidence[u["name"]].second = u["weakest"];
  std::vector<SliceRow> rows;
  for (const auto& [slice, dice] : scores.sliceDice) {
    const auto it = confidence.find(slice);
    rows.push_back({slice, it == confidence.end() ? "" : it->second.second, dice,
                    it == confidence.end() ? 0.0 : it->second.first});
  }
  return rows;
}

// Semi-automatic use: the truth's end-diastolic SA contours given as an expert's.
void runGivenContours(const Settings& s, const fs::path& dir, VariantResult& v)
{
  const auto truth = readContours(dir / "study/truth/contours.csv");
  std::vector<ContourPoint> drawn;
  for (const ContourPoint& c : truth)
    if (c.frame == 0 && c.slice.rfind("SA", 0) == 0)
      drawn.push_back(c);
  writeContours(drawn, dir / "drawn.csv");
  const fs::path out = dir / "given";
  v.given = runStage(s,
                     {"segment", (dir / "study").string(), "--no-markers", "--no-pictures", "--init-contours",
                      (dir / "drawn.csv").string(), "-o", out.string()},
                     dir / "given");
  if (v.given.outcome != Outcome::Ok)
    return;
  const auto ours = readContours(out / "contours.csv");
  std::ifstream in(out / "segmentation.json");
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_discarded())
    v.givenEsDice = minSaDiceAt(ours, truth, j.value("end_systolic_frame", -1));
  v.givenMovedMm = largestMove(drawn, ours);
}

VariantResult runVariant(const Settings& s, const Variant& variant)
{
  VariantResult v;
  v.variant = variant;
  char name[16];
  std::snprintf(name, sizeof name, "v%03d", variant.index);
  const fs::path dir = s.work / name, study = dir / "study", seg = dir / "segment", fit = dir / "fit";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<std::string> args = {"phantom", "-o", study.string()};
  for (const std::string& a : variant.phantomArguments())
    args.push_back(a);
  v.phantom = runStage(s, args, dir / "phantom");
  if (v.phantom.outcome == Outcome::Ok)
    v.segment = runStage(s, {"segment", study.string(), "-o", seg.string(), "--no-pictures"}, dir / "segment");
  if (v.segment.outcome == Outcome::Ok) {
    const double px = variant.pixelSize;
    v.scores = scoreSegmentation(readContours(seg / "contours.csv"), readContours(study / "truth/contours.csv"),
                                 readMarkers(seg / "markers.csv"), readMarkers(study / "truth/markers.csv"),
                                 3.0 / px);
    v.slices = sliceRows(seg / "segmentation.json", v.scores);
    if (s.givenContours && !s.quick)
      runGivenContours(s, dir, v);
    v.fit = runStage(s,
                     {"fit", "--contours", (seg / "contours.csv").string(), "--truth",
                      (study / "truth/surface_f00.vtp").string(), "-o", fit.string(), "--no-fem"},
                     dir / "fit");
    if (v.fit.outcome == Outcome::Ok)
      scoreFit(fit / "summary.json", v);
  }
  if (!s.keep && !faulted(v))
    fs::remove_all(dir);
  return v;
}

const char* word(Outcome o)
{
  switch (o) {
  case Outcome::Ok: return "ok";
  case Outcome::Refused: return "refused";
  case Outcome::Fault: return "FAULT";
  case Outcome::Skipped: return "-";
  }
  return "?";
}

void printRow(const VariantResult& v)
{
  const SegmentationScores& c = v.scores;
  std::printf("%3d %-16s %-7s %-7s %-7s dice %.3f la %.2f miss %d/%d rec %.3f prec %.3f err %.2f sw %d fit %.3f "
              "q %.3f given %.3f  %5.1f s | %s\n",
              v.variant.index, v.variant.group().c_str(), word(v.phantom.outcome), word(v.segment.outcome),
              word(v.fit.outcome), c.minSaDice, c.laDistancePx, c.saMissing, c.laMissing, c.recall(), c.precision(),
              c.medianErrorPx, c.identitySwitches, v.fitMeanMm, v.fitQualityMin, v.givenEsDice, v.segment.seconds,
              v.variant.describe().c_str());
  for (const StageResult* st : {&v.phantom, &v.segment, &v.fit, &v.given})
    if (!st->message.empty())
      std::printf("      %s: %s\n", word(st->outcome), st->message.c_str());
  std::fflush(stdout);
}

double medianOf(std::vector<double> x)
{
  std::vector<double> y;
  for (double a : x)
    if (!std::isnan(a))
      y.push_back(a);
  if (y.empty())
    return NAN;
  std::sort(y.begin(), y.end());
  return y[y.size() / 2];
}

// The extreme of the values that are not NaN (NaN when none): `sign` 1 the largest, -1 the smallest.
double extremeOf(const std::vector<double>& x, double sign)
{
  double m = NAN;
  for (double a : x)
    if (!std::isnan(a) && (std::isnan(m) || sign * a > sign * m))
      m = a;
  return m;
}

double minOf(const std::vector<double>& x) { return extremeOf(x, -1); }
double maxOf(const std::vector<double>& x) { return extremeOf(x, 1); }

void printGroups(const std::vector<VariantResult>& all)
{
  std::map<std::string, std::vector<const VariantResult*>> groups;
  for (const auto& v : all) {
    groups[v.variant.group()].push_back(&v);
    groups["all"].push_back(&v);
  }
  std::printf("\n| group | runs | faults | refused (phantom/segment/fit) | SA Dice min / median | marker recall "
              "min / median | precision min / median | median error px (max) | identity switches | fit mean mm "
              "(median) | LA distance px median (max) | ED given: ES Dice min, moved mm max |"
              "\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& [name, vs] : groups) {
    int faults = 0, refP = 0, refS = 0, refF = 0, switches = 0;
    std::vector<double> dice, rec, prec, err, fitMm, la, givenDice, moved;
    for (const VariantResult* v : vs) {
      faults += faulted(*v);
      refP += v->phantom.outcome == Outcome::Refused;
      refS += v->segment.outcome == Outcome::Refused;
      refF += v->fit.outcome == Outcome::Refused;
      if (v->segment.outcome != Outcome::Ok)
        continue;
      dice.push_back(v->scores.minSaDice);
      rec.push_back(v->scores.recall());
      prec.push_back(v->scores.precision());
      err.push_back(v->scores.medianErrorPx);
      switches += v->scores.identitySwitches;
      fitMm.push_back(v->fitMeanMm);
      la.push_back(v->scores.laDistancePx);
      givenDice.push_back(v->givenEsDice);
      moved.push_back(v->givenMovedMm);
    }
    std::printf("| %s | %zu | %d | %d/%d/%d | %.3f / %.3f | %.3f / %.3f | %.3f / %.3f | %.2f (%.2f) | %d | %.3f "
                "| %.2f (%.2f) | %.3f, %.4f |\n",
                name.c_str(), vs.size(), faults, refP, refS, refF, minOf(dice), medianOf(dice), minOf(rec),
                medianOf(rec), minOf(prec), medianOf(prec), medianOf(err), maxOf(err), switches, medianOf(fitMm),
                medianOf(la), maxOf(la), minOf(givenDice), maxOf(moved));
  }
}

// Per option group: the SA slices' Dice (share >= 0.88, median) and whether confidence ranks
// the bad ones first: of the slices with Dice < 0.88, how many are among the 5 % (at least
// one) least sure of the group.
void printSliceConfidence(const std::vector<VariantResult>& all)
{
  std::map<std::string, std::vector<const SliceRow*>> groups;
  for (const auto& v : all)
    for (const SliceRow& r : v.slices) {
      groups[v.variant.group()].push_back(&r);
      groups["all"].push_back(&r);
    }
  std::printf("\n| group | SA slices | Dice >= 0.88 | median Dice | Dice < 0.88 | of them in the 5 %% least sure |"
              "\n|---|---|---|---|---|---|\n");
  for (auto& [name, rows] : groups) {
    std::vector<double> dice;
    int good = 0, bad = 0;
    for (const SliceRow* r : rows) {
      dice.push_back(r->dice);
      good += r->dice >= 0.88;
      bad += r->dice < 0.88;
    }
    std::stable_sort(rows.begin(), rows.end(), [](const SliceRow* a, const SliceRow* b) {
      return a->confidence < b->confidence;
    });
    const std::size_t lowest = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(0.05 * rows.size())));
    int caught = 0;
    for (std::size_t k = 0; k < lowest && k < rows.size(); ++k)
      caught += rows[k]->dice < 0.88;
    std::printf("| %s | %zu | %.1f %% | %.3f | %d | %d (%zu slices) |\n", name.c_str(), rows.size(),
                100.0 * good / std::max<std::size_t>(1, rows.size()), medianOf(dice), bad, caught, lowest);
  }
}

void writeSlicesCsv(const fs::path& path, const std::vector<VariantResult>& all)
{
  std::ofstream o(path);
  o << "index,group,slice,dice,confidence,weakest\n";
  for (const auto& v : all)
    for (const SliceRow& r : v.slices)
      o << v.variant.index << ',' << v.variant.group() << ',' << r.slice << ',' << r.dice << ',' << r.confidence
        << ',' << r.weakest << '\n';
}

void writeCsv(const fs::path& path, const std::vector<VariantResult>& all)
{
  std::ofstream o(path);
  o << "index,group,phantom,segment,fit,min_sa_dice,sa_missing,la_missing,recall,precision,median_error_px,"
       "identity_switches,fit_mean_mm,fit_quality_min,segment_seconds,la_distance_px,given_es_dice,given_moved_mm,"
       "reason,options\n";
  for (const auto& v : all) {
    std::string reason;
    for (const StageResult* st : {&v.phantom, &v.segment, &v.fit, &v.given})
      if (!st->message.empty())
        reason = st->message;
    for (char& ch : reason)
      if (ch == ',' || ch == '"')
        ch = ';';
    o << v.variant.index << ',' << v.variant.group() << ',' << word(v.phantom.outcome) << ','
      << word(v.segment.outcome) << ',' << word(v.fit.outcome) << ',' << v.scores.minSaDice << ','
      << v.scores.saMissing << ',' << v.scores.laMissing << ',' << v.scores.recall() << ',' << v.scores.precision()
      << ',' << v.scores.medianErrorPx << ',' << v.scores.identitySwitches << ',' << v.fitMeanMm << ','
      << v.fitQualityMin << ',' << v.segment.seconds << ',' << v.scores.laDistancePx << ',' << v.givenEsDice << ','
      << v.givenMovedMm << ',' << reason << ',' << v.variant.describe() << '\n';
  }
}

Settings parse(int argc, char** argv)
{
  Settings s;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc)
        throw std::runtime_error(a + " needs a value");
      return argv[++i];
    };
    if (a == "--tagmesh") s.tagmesh = value();
    else if (a == "--work") s.work = value();
    else if (a == "--runs") s.runs = std::stoi(value());
    else if (a == "--from") s.from = std::stoi(value());
    else if (a == "--only") s.only = std::stoi(value());
    else if (a == "--jobs") s.jobs = std::max(1, std::stoi(value()));
    else if (a == "--timeout") s.timeout = std::stod(value());
    else if (a == "--sweep-seed") s.sweepSeed = std::stoull(value());
    else if (a == "--quick") s.quick = true;
    else if (a == "--keep") s.keep = true;
    else if (a == "--no-given-contours") s.givenContours = false;
    else if (a == "--cine") s.cine = true;
    else throw std::runtime_error("unknown option " + a);
  }
  return s;
}

} // namespace

int main(int argc, char** argv)
{
  Settings s;
  try {
    s = parse(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "TagMeshRobustnessSweep: %s\n", e.what());
    return 2;
  }
  fs::create_directories(s.work);
  std::vector<Variant> variants;
  for (int k = s.only >= 0 ? s.only : s.from; k < (s.only >= 0 ? s.only + 1 : s.from + s.runs); ++k) {
    Variant v = drawVariant(s.sweepSeed, k);
    if (s.cine)
      v = cineVariant(v);
    variants.push_back(s.quick ? quickVariant(v) : v);
  }
  std::vector<VariantResult> results(variants.size());
  std::atomic<std::size_t> next{0};
  std::mutex print;
  auto worker = [&]() {
    for (std::size_t k; (k = next++) < variants.size();) {
      results[k] = runVariant(s, variants[k]);
      std::lock_guard<std::mutex> lock(print);
      printRow(results[k]);
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < s.jobs; ++j)
    pool.emplace_back(worker);
  for (auto& t : pool)
    t.join();
  printGroups(results);
  printSliceConfidence(results);
  writeCsv(s.work / "sweep.csv", results);
  writeSlicesCsv(s.work / "slices.csv", results);
  int faults = 0;
  for (const auto& v : results)
    faults += faulted(v);
  std::printf("\n%d of %zu variants faulted; table in %s\n", faults, results.size(), (s.work / "sweep.csv").c_str());
  return faults ? 1 : 0;
}
