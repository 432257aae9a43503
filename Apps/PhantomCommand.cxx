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
                                            "Example: tagmesh phantom -o study --seed 7 --snr 15\n"
                                            "         tagmesh phantom -o hard --realism high --matrix 192 156");
  struct Args {
    std::string out;
    phantom::PhantomOptions o;
    bool noTags = false;
    std::vector<int> matrix{144};
    std::string contrast = "tagged", realism = "none";
    std::string slabProfile = phantom::slabProfileName(phantom::PhantomOptions{}.refinedSlab);
    double baseDescent = 10;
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
  cmd->add_option("--slice-gap", args->o.sliceGap,
                  "Distance between SA slice centres, mm (slices past the apex, 94 mm below the base, show no LV)")->capture_default_str();
  cmd->add_option("--pixel-size", args->o.pixelSize, "In-plane pixel size, mm")->capture_default_str();
  cmd->add_option("--matrix", args->matrix, "Image columns and rows, pixels (one value: square; default 144)")
      ->expected(1, 2)
      ->type_name("C [R]");
  cmd->add_option("--rr", args->o.rrInterval, "RR interval, ms")->capture_default_str();
  cmd->add_option("--variation", args->o.variation, "Non-rigid subject variation (0 = generic shape)")
      ->capture_default_str();
  cmd->add_flag("--no-tags", args->noTags, "Untagged cine images");
  cmd->add_option("--slab-profile", args->slabProfile,
                  "Slice profile: refined (12 heights through the slab where a boundary crosses it), or quarters "
                  "(4 heights everywhere, as ExampleData was written)")
      ->check(CLI::IsMember({phantom::slabProfileName(true), phantom::slabProfileName(false)}))
      ->capture_default_str();
  // Realism (docs/phantom.md, "Realism options"); --realism high turns on all but --contrast.
  cmd->add_option("--realism", args->realism, "Preset: none, or high (every realism option at its preset value "
                                              "unless given)")
      ->check(CLI::IsMember({"none", "high"}))
      ->capture_default_str();
  cmd->add_option("--misregistration", args->o.misregistration,
                  "Breath-hold misregistration: each slice's heart shifted in-plane by up to this, mm [high: 5]")
      ->capture_default_str();
  cmd->add_option("--coil-bias", args->o.coilBias, "Coil sensitivity within 1 +/- this over the field of view [high: 0.4]")
      ->capture_default_str();
  cmd->add_flag("--papillary,!--no-papillary", args->o.papillary, "Papillary muscles and trabeculae [high: on]");
  cmd->add_option("--epicardial-fat", args->o.epicardialFat,
                  "Epicardial fat up to this thick (AV and interventricular grooves), mm [high: 6]")
      ->capture_default_str();
  cmd->add_option("--contrast", args->contrast, "tagged, or cine (untagged bSSFP, implies --no-tags)")
      ->check(CLI::IsMember({"tagged", "cine"}))
      ->capture_default_str();
  cmd->add_flag("--small-heart,!--no-small-heart", args->o.smallHeart,
                "Small heart with thick walls, apical cavity nearly closed at ES [high: on]");
  cmd->add_option("--blood-washout-frames", args->o.bloodWashoutFrames,
                  "Blood tags gone within this many frames, bent by flow (0: 60 ms fade) [high: 3]")
      ->capture_default_str();
  auto* descent = cmd->add_option("--base-descent", args->baseDescent,
                                  "Base moves this far towards the apex at ES, mm (default: 15 % shortening) [high: 10]");
  cmd->callback([args, &global, cmd, descent]() {
    args->o.tags = !args->noTags;
    args->o.matrix = args->matrix.at(0);
    args->o.matrixRows = args->matrix.size() > 1 ? args->matrix[1] : 0;
    args->o.contrast = phantom::parseContrast(args->contrast);
    args->o.refinedSlab = phantom::parseSlabProfile(args->slabProfile);
    if (descent->count() > 0)
      args->o.baseDescent = args->baseDescent;
    if (args->realism == "high")
      phantom::applyRealismHigh(args->o, [cmd](const std::string& flag) {
        const CLI::Option* opt = cmd->get_option_no_throw(flag); // also holds the --no- form
        return opt != nullptr && opt->count() > 0;
      });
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
