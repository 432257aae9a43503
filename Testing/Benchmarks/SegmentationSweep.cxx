// Robustness sweep and speed of the segmentation stage on phantom studies: SNR 8/15/30, tag
// spacing 5/7/9 mm, tag angle 0/30/45 degrees, and untagged cine, each varied alone from the
// defaults. Prints one table row per study (Dice, contour distance, marker recall, precision,
// localisation at ED, markers kept and error at ES) and the time of a 9-slice single-frame
// study and of the whole 20-frame study. Not a test: scripts/benchmark-segmentation.sh runs it.
#include "tagmesh/phantom/PhantomStudy.h"
#include "tagmesh/segmentation/SegmentStudy.h"
#include "tagmesh/segmentation/SegmentationAgreement.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;
using namespace tagmesh;

namespace {

double median(std::vector<double> v)
{
  if (v.empty())
    return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double seconds(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void row(const std::string& name, const phantom::PhantomOptions& po, const fs::path& work)
{
  const fs::path dir = work / name;
  fs::remove_all(dir);
  phantom::writePhantomStudy(po, dir);
  const Study study = loadStudy(dir);
  const auto t0 = std::chrono::steady_clock::now();
  const StudySegmentation seg = segmentStudy(study);
  const double t = seconds(t0);
  const auto truthC = readContours(dir / "truth/contours.csv");
  const auto truthM = readMarkers(dir / "truth/markers.csv");
  double minDice = 1, maxDist = 0, laDist = 0;
  int missing = 0;
  for (const auto& a : compareContours(seg.contours, truthC)) {
    if ((a.frame != 0 && a.frame != seg.endSystolicFrame) || !a.inReference)
      continue;
    if (!a.inResult) {
      ++missing;
      continue;
    }
    if (a.slice.rfind("SA", 0) == 0) {
      minDice = std::min(minDice, a.dice);
      maxDist = std::max(maxDist, 0.5 * (a.endoDistance + a.epiDistance));
    } else
      laDist = std::max(laDist, std::max(a.endoDistance, a.epiDistance));
  }
  int ref = 0, res = 0, matched = 0, refEs = 0, matchedEs = 0;
  std::vector<double> err, errEs;
  for (const auto& a : compareMarkers(seg.markers, truthM, 1.5)) {
    if (a.frame == 0) {
      ref += a.reference;
      res += a.result;
      matched += a.matched;
      err.insert(err.end(), a.errors.begin(), a.errors.end());
    } else if (a.frame == seg.endSystolicFrame) {
      refEs += a.reference;
      matchedEs += a.matched;
      errEs.insert(errEs.end(), a.errors.begin(), a.errors.end());
    }
  }
  auto ratio = [](int a, int b) { return b ? static_cast<double>(a) / b : NAN; };
  std::printf("%-14s %8.3f %8.2f %7.2f %5d %7.3f %7.3f %7.3f %7.3f %7.3f %7.1f\n", name.c_str(), minDice, maxDist,
              laDist, missing, ratio(matched, ref), ratio(matched, res), median(err), ratio(matchedEs, refEs),
              median(errEs), t);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  const fs::path work = argc > 1 ? fs::path(argv[1]) : fs::temp_directory_path() / "tagmesh-segmentation-sweep";
  fs::create_directories(work);
  std::printf("%-14s %8s %8s %7s %5s %7s %7s %7s %7s %7s %7s\n", "study", "minDice", "SAdist", "LAdist", "miss",
              "recall", "precis", "err_ED", "rec_ES", "err_ES", "seconds");
  const phantom::PhantomOptions base;
  row("default", base, work);
  for (double snr : {8.0, 15.0, 30.0}) {
    auto o = base;
    o.snr = snr;
    row("snr" + std::to_string(static_cast<int>(snr)), o, work);
  }
  for (double s : {5.0, 9.0}) {
    auto o = base;
    o.tagSpacing = s;
    row("spacing" + std::to_string(static_cast<int>(s)) + "mm", o, work);
  }
  for (double a : {0.0, 30.0}) {
    auto o = base;
    o.tagAngle = a;
    row("angle" + std::to_string(static_cast<int>(a)), o, work);
  }
  auto cine = base;
  cine.tags = false;
  row("untagged", cine, work);
  // Speed: a 9-slice single-frame study (the end-diastolic frame only).
  auto single = base;
  single.frames = 1;
  const fs::path dir = work / "single-frame";
  fs::remove_all(dir);
  phantom::writePhantomStudy(single, dir);
  const Study study = loadStudy(dir);
  double best = 1e9;
  for (int k = 0; k < 3; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    segmentStudy(study);
    best = std::min(best, seconds(t0));
  }
  std::printf("single frame, 9 slices: %.3f s (%.1f ms per slice), best of 3\n", best, 1000 * best / 9);
  return 0;
}
