// `tagmesh segment STUDY -o OUT`: LV contours and material markers of every slice and frame.
#include "Commands.h"
#include "ProgressBar.h"

#include "SliceConfidenceJson.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/OutputStage.h"
#include "tagmesh/segmentation/SegmentStudy.h"
#include "tagmesh/segmentation/SliceOverlay.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;

namespace tagmesh::app {

void addSegmentCommand(CLI::App& app, const GlobalOptions& global)
{
  auto* cmd = app.add_subcommand("segment", "Find LV contours and tag-intersection markers in a tMRI study\n"
                                            "Example: tagmesh segment ExampleData/study -o seg");
  struct Args {
    std::string study;
    std::string out;
    std::vector<double> seed;
    std::string initContours;
    std::string points;
    bool noMarkers = false;
    bool noPictures = false;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("study", args->study, "DICOM folder, study.json, or a folder holding study.json")->required();
  cmd->add_option("-o,--output", args->out, "Output folder")->required();
  cmd->add_option("--seed", args->seed, "A point in the LV cavity, patient mm (x y z); default: found automatically")
      ->expected(3);
  cmd->add_option("--init-contours", args->initContours,
                  "contours.csv with endo/epi contours of some SA slices and frames (e.g. drawn at end-diastole): kept there, propagated to the other frames");
  cmd->add_option("--points", args->points,
                  "CSV slice,x,y,z: a point clicked in the LV cavity of some SA slices (patient mm), one each");
  cmd->add_flag("--no-markers", args->noMarkers, "Contours only");
  cmd->add_flag("--no-pictures", args->noPictures, "Do not draw the ED/ES slice pictures");
  cmd->add_flag("--json", args->json, "Print the summary as JSON");
  cmd->callback([args, &global]() {
    refuseOutputOverInputs(args->out, {args->study, args->initContours, args->points});
    const auto t0 = std::chrono::steady_clock::now();
    ProgressBar bar(global.quiet);
    const Study study = loadStudy(args->study, [&](double f) { bar.update("reading", 0.1 * f); });
    SegmentationOptions opt;
    opt.markers = !args->noMarkers;
    if (!args->seed.empty())
      opt.seed = Eigen::Vector3d(args->seed[0], args->seed[1], args->seed[2]);
    if (!args->initContours.empty())
      opt.initialContours = readContours(args->initContours);
    if (!args->points.empty())
      opt.points = readSlicePoints(args->points);
    const StudySegmentation seg =
        segmentStudy(study, opt, [&](double f, const std::string& what) { bar.update(what, 0.1 + 0.85 * f); });
    OutputStage stage(args->out);
    writeContours(seg.contours, stage.path("contours.csv"));
    writeMarkers(seg.markers, stage.path("markers.csv"));
    writeMarkersVtp(seg.markers, stage.path("markers.vtp"));
    nlohmann::json summary;
    summary["study"] = fs::absolute(args->study).string();
    summary["end_diastolic_frame"] = seg.endDiastolicFrame;
    summary["end_systolic_frame"] = seg.endSystolicFrame;
    summary["contour_points"] = seg.contours.size();
    summary["marker_rows"] = seg.markers.size();
    nlohmann::json slices = nlohmann::json::array();
    for (std::size_t s = 0; s < seg.slices.size(); ++s) {
      const auto& r = seg.slices[s];
      nlohmann::json fam = nlohmann::json::array();
      for (const auto& f : r.families)
        fam.push_back({{"spacing_px", f.spacing}, {"angle_deg", f.angle}});
      slices.push_back({{"name", r.name},
                        {"role", toString(r.role)},
                        {"tag_families", fam},
                        {"tag_families_estimated", r.familiesEstimated},
                        {"lv_centre_px", {r.centre.x(), r.centre.y()}},
                        {"frames_with_contours", r.framesWithContours},
                        {"frames_left_out", r.leftOut},
                        {"markers_ed", r.markersAtEndDiastole}});
      if (r.confidence)
        slices.back()["confidence"] = confidenceJson(*r.confidence);
      if (args->noPictures)
        continue;
      const StudyImage& sl = study.slices[s];
      for (int f : {seg.endDiastolicFrame, seg.endSystolicFrame}) {
        bar.update("pictures", 0.95 + 0.05 * s / seg.slices.size());
        OverlayOptions ov;
        ov.title = sl.name + " frame " + std::to_string(f) + (f == seg.endSystolicFrame ? " (ES)" : " (ED)");
        if (r.confidence && r.confidence->value() < kLowConfidence)
          ov.title += " - unsure";
        const std::string name = "slices/" + sl.name + "_f" + (f < 10 ? "0" : "") + std::to_string(f) + ".png";
        writeSliceOverlay(sl.image, f, sl.name, seg.contours, seg.markers, stage.path(name), ov);
      }
    }
    summary["slices"] = slices;
    summary["unsure_slices"] = unsureSlicesJson(seg);
    nlohmann::json leftOut = nlohmann::json::array();
    for (const auto& [name, reason] : study.leftOut)
      leftOut.push_back({{"name", name}, {"reason", reason}});
    summary["series_left_out"] = leftOut;
    summary["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    writeFileAtomically(stage.path("segmentation.json"), summary.dump(2) + "\n");
    stage.commit();
    bar.finish();
    if (global.quiet)
      return;
    if (args->json) {
      std::cout << summary.dump(2) << "\n";
      return;
    }
    std::cout << "segmented " << study.slices.size() << " slices x " << study.frameCount() << " frames: "
              << seg.contours.size() << " contour points, " << seg.markers.size() << " marker rows -> "
              << args->out << " (" << formatNumber(summary["seconds"].get<double>(), 1) << " s)\n";
    if (const std::string unsure = unsureSlicesText(summary["unsure_slices"]); !unsure.empty())
      std::cout << "  unsure slices (check their pictures): " << unsure << "\n";
  });
}

} // namespace tagmesh::app
