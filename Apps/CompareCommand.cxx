// `tagmesh compare SEG REF`: agreement of a segmentation with reference contours and markers
// (the phantom's truth folder, or tables drawn by hand), per slice at chosen frames.
#include "Commands.h"

#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/SegmentationAgreement.h"
#include "tagmesh/segmentation/Median.h"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>

namespace fs = std::filesystem;

namespace tagmesh::app {
namespace {

} // namespace

void addCompareCommand(CLI::App& app, const GlobalOptions& global)
{
  auto* cmd = app.add_subcommand("compare", "Compare a segmentation with reference contours and markers\n"
                                            "Example: tagmesh compare seg ExampleData/study/truth --frames 0 7");
  struct Args {
    std::string result, reference;
    std::vector<int> frames;
    double radius = 2.0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("result", args->result, "Folder with contours.csv and markers.csv")->required();
  cmd->add_option("reference", args->reference, "Folder with the reference contours.csv and markers.csv")->required();
  cmd->add_option("--frames", args->frames, "Frames to report (default: all)");
  cmd->add_option("--radius", args->radius, "Marker pairing radius, pixels")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->callback([args, &global]() {
    const fs::path R(args->result), T(args->reference);
    const auto contours = compareContours(readContours(R / "contours.csv"), readContours(T / "contours.csv"));
    std::vector<MarkerAgreement> markers;
    if (fs::exists(R / "markers.csv") && fs::exists(T / "markers.csv"))
      markers = compareMarkers(readMarkers(R / "markers.csv"), readMarkers(T / "markers.csv"), args->radius);
    std::map<std::pair<std::string, int>, const MarkerAgreement*> mk;
    for (const auto& m : markers)
      mk[{m.slice, m.frame}] = &m;
    auto wanted = [&](int f) {
      return args->frames.empty() || std::find(args->frames.begin(), args->frames.end(), f) != args->frames.end();
    };
    if (global.quiet)
      return;
    std::cout << "slice  frame  dice   endo_px  epi_px  markers ref/res/matched  median_err_px\n";
    for (const auto& a : contours) {
      if (!wanted(a.frame))
        continue;
      std::cout << std::left << std::setw(7) << a.slice << std::setw(7) << a.frame;
      if (!a.inReference || !a.inResult)
        std::cout << (a.inReference ? "missing in result" : "not in reference");
      else
        std::cout << std::setw(7) << formatNumber(a.dice, 3) << std::setw(9) << formatNumber(a.endoDistance, 2)
                  << std::setw(8) << formatNumber(a.epiDistance, 2);
      const auto it = mk.find({a.slice, a.frame});
      if (it != mk.end())
        std::cout << "  " << it->second->reference << "/" << it->second->result << "/" << it->second->matched << "  "
                  << formatNumber(median(it->second->errors), 3);
      std::cout << "\n";
    }
  });
}

} // namespace tagmesh::app
