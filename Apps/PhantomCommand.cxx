// `tagmesh phantom`: write a synthetic tagged-MRI study with exact ground truth.
#include "Commands.h"
#include "ProgressBar.h"

#include "tagmesh/phantom/PhantomStudy.h"
#include "tagmesh/segmentation/CsvTable.h"

#include <iostream>

namespace tagmesh::app {

void addPhantomCommand(CLI::App& app, const GlobalOptions& global)
{
  auto* cmd = app.add_subcommand("phantom", "Write a synthetic tagged cardiac MRI study with its ground truth\n"
                                            "Example: tagmesh phantom -o study --seed 7 --snr 15");
  struct Args {
    std::string out;
    phantom::PhantomOptions o;
    bool noTags = false;
    std::vector<int> matrix{144};
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("-o,--output", args->out, "Output folder (created; files inside are replaced)")->required();
  cmd->add_option("--seed", args->o.seed, "Subject and noise seed")->capture_default_str();
  cmd->add_option("--snr", args->o.snr, "Myocardial signal / noise sigma")->capture_default_str();
  cmd->add_option("--tag-spacing", args->o.tagSpacing, "Tag spacing, mm")->capture_default_str();
  cmd->add_option("--tag-angle", args->o.tagAngle, "SA tag angle against the image rows, degrees")->capture_default_str();
  cmd->add_option("--sa-slices", args->o.saSlices, "Number of short-axis slices")->capture_default_str();
  cmd->add_option("--la-slices", args->o.laSlices, "Number of long-axis slices")->capture_default_str();
  cmd->add_option("--frames", args->o.frames, "Frames per heart cycle")->capture_default_str();
  cmd->add_option("--slice-thickness", args->o.sliceThickness, "Slice thickness, mm")->capture_default_str();
  cmd->add_option("--slice-gap", args->o.sliceGap, "Distance between SA slice centres, mm")->capture_default_str();
  cmd->add_option("--pixel-size", args->o.pixelSize, "In-plane pixel size, mm")->capture_default_str();
  cmd->add_option("--matrix", args->matrix, "Image columns [rows] in pixels (one value: square)")
      ->expected(1, 2)
      ->capture_default_str();
  cmd->add_option("--rr", args->o.rrInterval, "RR interval, ms")->capture_default_str();
  cmd->add_option("--variation", args->o.variation, "Non-rigid subject variation (0 = generic shape)")
      ->capture_default_str();
  cmd->add_flag("--no-tags", args->noTags, "Untagged cine images");
  cmd->callback([args, &global]() {
    args->o.tags = !args->noTags;
    args->o.matrix = args->matrix.front();
    args->o.matrixRows = args->matrix.size() > 1 ? args->matrix[1] : 0;
    ProgressBar bar(global.quiet);
    const auto sum = phantom::writePhantomStudy(args->o, args->out,
                                                [&bar](const std::string& s, double f) { bar.update(s, f); });
    bar.finish();
    if (!global.quiet)
      std::cout << "phantom study written to " << args->out << ": " << sum.slices << " slices x " << sum.frames
                << " frames, " << sum.markers << " marker rows; true ED cavity " << formatNumber(sum.edCavityMl, 1)
                << " mL, ES " << formatNumber(sum.esCavityMl, 1) << " mL, EF "
                << formatNumber(100 * sum.ejectionFraction, 1) << "%, myocardium "
                << formatNumber(sum.myocardialVolumeMl, 1) << " mL (" << formatNumber(sum.seconds, 1) << " s)\n";
    if (global.verbose)
      std::cout << "  subject, tag origin and volumes per frame: " << args->out << "/truth/subject.json\n"
                << "  true contours: " << args->out << "/truth/contours.csv, markers: " << args->out
                << "/truth/markers.csv, surfaces: " << args->out << "/truth/surface_fNN.vtp\n";
  });
}

} // namespace tagmesh::app
