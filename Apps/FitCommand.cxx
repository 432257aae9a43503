// `tagmesh fit`: from a tMRI study (or contours) to the fitted LV surface, every stage
// written.
#include "Commands.h"
#include "FitPipeline.h"
#include "SliceConfidenceJson.h"
#include "ProgressBar.h"

#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/OutputStage.h"

#include <iostream>

namespace tagmesh::app {

void printFitSummary(const nlohmann::json& s, const std::string& out)
{
  const auto& q = s["quality"];
  std::cout << "fitted " << s["landmarks"].get<std::size_t>() << " landmarks at frame " << s["frame"].get<int>()
            << " -> " << out << "/fitted.vtp\n"
            << "  landmark residual max " << formatNumber(s["landmark_residual_mm"]["max"].get<double>(), 4)
            << " mm; radius ratio mean " << formatNumber(q["mean"].get<double>(), 3) << ", min "
            << formatNumber(q["min"].get<double>(), 3) << " (TPS baseline "
            << formatNumber(s["tps"]["quality"]["mean"].get<double>(), 3) << ")\n"
            << "  landmarks slid " << formatNumber(s["landmark_slide_mm"].get<double>(), 2) << " mm on average; "
            << s["base_limited_vertices"].get<int>() << " vertices held on the base plane\n"
            << "  cuts by the slice planes to the contours: mean "
            << formatNumber(s["contour_distance_mm"]["mean"].get<double>(), 3) << " mm, max "
            << formatNumber(s["contour_distance_mm"]["max"].get<double>(), 2) << " mm (TPS baseline "
            << formatNumber(s["tps"]["contour_distance_mm"]["mean"].get<double>(), 3) << " mm)\n";
  if (s.contains("slice_correction")) {
    const auto& c = s["slice_correction"];
    const bool line = c["method"] == "centre line";
    std::cout << "  slice shifts (breath-hold correction" << (line ? " onto the SA centres' line" : "") << "): largest "
              << formatNumber(c["largest_shift_mm"].get<double>(), 2) << " mm; "
              << (line ? "centres to the line " : "SA-LA crossings to their contours ")
              << formatNumber(c["rms_before_mm"].get<double>(), 2)
              << " -> " << formatNumber(c["rms_after_mm"].get<double>(), 2) << " mm rms\n";
  }
  if (s.contains("stack_placement")) {
    const auto& p = s["stack_placement"];
    std::cout << "  no long-axis contours: the model's radius profile puts the base "
              << formatNumber(p["base_depth_mm"].get<double>(), 1) << " mm above the basal slice and the apex "
              << formatNumber(p["length_mm"].get<double>(), 1) << " mm below the base (radii to the "
              << p["fitted"].get<std::string>() << "cardia " << formatNumber(p["radius_rms_mm"].get<double>(), 2)
              << " mm rms)\n";
  }
  if (s["folds"]["attempts"].size() > 1) {
    const auto& last = s["folds"]["attempts"].back();
    std::cout << "  the fit folded at landmark weight " << formatNumber(s["folds"]["attempts"][0]["landmark_weight"].get<double>(), 3)
              << "; shipped at " << formatNumber(s["landmark_weight"].get<double>(), 3);
    const bool reestimated = last["lsd_rotation_iterations"] != s["folds"]["attempts"][0]["lsd_rotation_iterations"];
    if (reestimated)
      std::cout << ", LSD's rotations re-estimated " << last["lsd_rotation_iterations"].get<int>() << " times";
    if (last["landmarks_lowered_near_folds"].get<int>() > 0)
      std::cout << (reestimated ? " and " : " with ") << last["landmarks_lowered_near_folds"].get<int>()
                << " landmarks near the folds weighed less";
    std::cout << " (summary.json: folds)\n";
  }
  if (s.contains("unsure_slices") && !s["unsure_slices"].empty())
    std::cout << "  unsure slices" << (s["unsure_slices"][0].value("used", true) ? " (fitted anyway): " : " left out: ")
              << unsureSlicesText(s["unsure_slices"]) << "\n";
  if (!s["landmarks_left_out"].empty())
    std::cout << "  " << s["landmarks_left_out"].size()
              << " landmarks left out: each contradicts a nearer one (listed in summary.json)\n";
  if (s.contains("cross_validation")) {
    const auto& o = s["cross_validation"]["overall"];
    auto line = [&](const char* m) {
      return o[m].contains("mean") ? formatNumber(o[m]["mean"].get<double>(), 3) + " / " +
                                         formatNumber(o[m]["p95"].get<double>(), 2) + " mm"
                                   : std::string("none");
    };
    std::cout << "  each SA slice left out, its contours to the fit (mean / p95): " << line("fit") << " (TPS "
              << line("tps") << ", exact " << line("exact") << ")\n";
  }
  if (s.contains("distance_to_truth_mm")) {
    const auto& d = s["distance_to_truth_mm"];
    const auto& b = s["tps"]["distance_to_truth_mm"];
    std::cout << "  distance to the true surface: mean " << formatNumber(d["mean"].get<double>(), 3) << " mm, Hausdorff "
              << formatNumber(d["hausdorff"].get<double>(), 2) << " mm (TPS baseline "
              << formatNumber(b["mean"].get<double>(), 3) << " / " << formatNumber(b["hausdorff"].get<double>(), 2)
              << " mm)\n";
  }
  if (s.contains("fem")) {
    const auto& f = s["fem"];
    std::cout << "  FEM mesh: " << f["tetrahedra"].get<long>() << " tetrahedra, " << f["nodes"].get<long>()
              << " nodes, min dihedral " << formatNumber(f["min_dihedral_deg"].get<double>(), 1)
              << " deg, max radius-edge ratio " << formatNumber(f["max_radius_edge_ratio"].get<double>(), 2) << ", "
              << formatNumber(f["volume_ml"].get<double>(), 1) << " mL -> " << out << "/myocardium.vtu, .feb\n";
    if (f.contains("markers"))
      std::cout << "  markers: " << f["markers"]["inside_tets"].get<long>() << " of " << f["markers"]["ids"].get<long>()
                << " inside the tetrahedra (" << f["markers"]["outside_tets"].get<long>()
                << " outside, reported in markers_fem.csv with tet -1)\n";
  }
  std::cout << "  seconds:";
  for (const auto& [stage, t] : s["seconds"].items())
    std::cout << " " << stage << " " << formatNumber(t.get<double>(), 3);
  std::cout << "\n";
}

void addFitCommand(CLI::App& app, const GlobalOptions& global)
{
  auto* cmd = app.add_subcommand("fit", "Fit the generic LV model to a tMRI study: segmentation, landmarks, global\n"
                                        "similarity, LSO, LSD, LSO (and the TPS baseline); writes every stage\n"
                                        "Example: tagmesh fit ExampleData/study -o fit");
  struct Args {
    std::string study, contours, mapping, model, out, truth, format = "csv", sliceInfo;
    int frame = -1;
    bool keepModelMesh = false, exact = false, noSliceCorrection = false, noSliding = false, noBaseLimit = false, noApicalRings = false, noFem = false, json = false;
    FitRequest request;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("study", a->study, "DICOM folder, study.json, or a folder holding study.json");
  cmd->add_option("--contours", a->contours, "contours.csv (or another tool's table, see --mapping) instead of a study");
  cmd->add_option("--mapping", a->mapping, "JSON column/label/role mapping of a foreign contour table (docs/formats.md)");
  cmd->add_option("--format", a->format, "Format of --contours: csv (a table, see --mapping) or guidepoints")
      ->check(CLI::IsMember({"csv", "guidepoints"}))
      ->capture_default_str();
  cmd->add_option("--slice-info", a->sliceInfo, "The SliceInfo file of a guide-point file (--format guidepoints)");
  cmd->add_option("--model", a->model, "Generic model (default: ExampleData/lv_model.vtp)");
  cmd->add_option("-o,--output", a->out, "Output folder")->required();
  cmd->add_option("--frame", a->frame, "Frame to fit (default: end-diastole; with --contours 0)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--truth", a->truth, "A true surface to score the fit against (e.g. truth/surface_f00.vtp)");
  cmd->add_flag("--keep-model-mesh", a->keepModelMesh, "Do not remesh a generic model of poor triangle quality");
  cmd->add_option("--sa-points", a->request.landmarks.shortAxisPoints, "Landmarks per short-axis contour")
      ->check(CLI::Range(3, 10000))
      ->capture_default_str();
  cmd->add_option("--la-points", a->request.landmarks.longAxisPoints, "Landmarks per long-axis contour")
      ->check(CLI::Range(2, 10000))
      ->capture_default_str();
  cmd->add_flag("--apex-landmark", a->request.landmarks.apex, "Add the apex landmarks of the LA slices");
  cmd->add_flag("--exact", a->exact,
                "The paper's fit: landmarks interpolated (weight 100, no robust rounds), contours as given, no slice correction");
  cmd->add_option("--landmark-weight", a->request.fit.lsd.weight,
                  "Landmark weight against the shape's 1 per vertex (100: interpolated; default: soft)")
      ->check(CLI::Range(0.01, 1e4))
      ->capture_default_str();
  cmd->add_option("--robust-rounds", a->request.fit.robustRounds,
                  "Rounds of Huber reweighting of the landmarks after LSD (0: off)")
      ->check(CLI::Range(0, 10))
      ->capture_default_str();
  cmd->add_option("--huber", a->request.fit.huberMm, "Huber threshold of the robust rounds, mm")
      ->check(CLI::Range(0.05, 20.0))
      ->capture_default_str();
  cmd->add_option("--lsd-iterations", a->request.fit.lsd.iterations, "LSD rotation re-estimations")
      ->check(CLI::Range(0, 20))
      ->capture_default_str();
  cmd->add_option("--gap-end-weight", a->request.landmarks.gapEndWeight,
                  "Weight of the landmarks at a contour piece's end next to a gap, times its point weight")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
  cmd->add_option("--contour-smoothing", a->request.contourSmoothing,
                  "Drawing noise smoothed out of the contours: Gaussian width along them, mm (0: as given)")
      ->check(CLI::Range(0.0, 20.0))
      ->capture_default_str();
  cmd->add_flag("--no-slice-correction", a->noSliceCorrection,
                "Fit the slices where they are (no breath-hold shift estimated from the SA-LA crossings)");
  cmd->add_option("--realign-rounds", a->request.realignment.maxRounds,
                  "Rounds refining the breath-hold shifts against the fit when the crossings saw misregistration "
                  "(0: the crossings' shifts alone)")
      ->check(CLI::Range(0, 20))
      ->capture_default_str();
  cmd->add_flag("--no-sliding", a->noSliding, "Keep the model landmarks where the pairing put them (no sliding before LSD)");
  cmd->add_option("--contour-rounds", a->request.fit.contours.rounds,
                  "Rounds of LSD pulling the surface's cuts by the slice planes onto the contours (0: off)")
      ->check(CLI::Range(0, 20))
      ->capture_default_str();
  cmd->add_option("--contour-weight", a->request.fit.contours.scale,
                  "Weight of a contour point relative to a landmark's")
      ->check(CLI::Range(1e-4, 1.0))
      ->capture_default_str();
  cmd->add_flag("--no-apical-rings", a->noApicalRings,
                "Attract only to the slices' contours, not to rings through the LA curves beyond the last SA slice");
  cmd->add_option("--ring-spacing", a->request.rings.spacing, "Apical rings: mm between their levels")
      ->check(CLI::Range(1.0, 50.0))
      ->capture_default_str();
  cmd->add_option("--ring-tolerance", a->request.ringTolerance,
                  "Apical rings: mm within which a cut point is not pulled towards them")
      ->check(CLI::Range(0.0, 3.0))
      ->capture_default_str();
  cmd->add_option("--epi-tip-cut", a->request.epiTipCut,
                  "mm of each LA epicardial curve's apical tip left out of contour attraction (0: none)")
      ->check(CLI::Range(0.0, 20.0))
      ->capture_default_str();
  cmd->add_flag("--no-base-limit", a->noBaseLimit,
                "Let the fit extend beyond the base plane given by the LA contours' ends");
  cmd->add_option("--cell-size", a->request.tets.cellSize, "FEM mesh: largest tetrahedron circumradius, mm")
      ->check(CLI::Range(0.5, 50.0))
      ->capture_default_str();
  cmd->add_option("--facet-size", a->request.tets.facetSize, "FEM mesh: boundary triangle size, mm")
      ->check(CLI::Range(0.5, 50.0))
      ->capture_default_str();
  cmd->add_option("--facet-distance", a->request.tets.facetDistance, "FEM mesh: boundary to fitted surface, mm")
      ->check(CLI::Range(0.01, 5.0))
      ->capture_default_str();
  cmd->add_flag("--no-fem", a->noFem, "Do not build the tetrahedral FEM mesh");
  cmd->add_flag("--cross-validate", a->request.crossValidate,
                "Leave each SA slice out in turn: its contours' distance to that fit, TPS and the exact fit");
  cmd->add_flag("--use-unsure-slices", a->request.useUnsureSlices,
                "Fit the slices the segmentation is unsure of too (default: left out, named in the summary)");
  cmd->add_flag("--json", a->json, "Print the summary as JSON");
  cmd->callback([a, cmd, &global]() {
    refuseOutputOverInputs(a->out, {a->study, a->contours, a->mapping, a->model, a->truth, a->sliceInfo});
    if (a->format == "guidepoints" && (a->sliceInfo.empty() || a->contours.empty() || !a->mapping.empty()))
      throw Error("fit: --format guidepoints reads --contours FILE with --slice-info FILE (and no --mapping)");
    if (a->format == "csv" && !a->sliceInfo.empty())
      throw Error("fit: --slice-info goes with --format guidepoints");
    if (a->study.empty() == a->contours.empty())
      throw Error("fit: give either a study or --contours");
    FitRequest r = a->request;
    r.study = a->study;
    r.contours = a->contours;
    r.guidePoints = a->format == "guidepoints";
    r.sliceInfo = a->sliceInfo;
    if (!a->mapping.empty())
      r.columns = readContourColumns(a->mapping);
    r.model = a->model.empty() ? exampleDataDir() / "lv_model.vtp" : std::filesystem::path(a->model);
    r.truth = a->truth;
    if (a->frame >= 0)
      r.frame = a->frame;
    r.remeshModel = !a->keepModelMesh;
    r.baseLimit = !a->noBaseLimit;
    r.apicalRings = !a->noApicalRings;
    r.fit.slide = !a->noSliding;
    r.sliceCorrection = !a->noSliceCorrection;
    if (a->exact) {
      if (cmd->count("--landmark-weight") || cmd->count("--contour-smoothing") || cmd->count("--robust-rounds") ||
          cmd->count("--huber") || cmd->count("--gap-end-weight") || a->noSliceCorrection)
        throw Error("fit: --exact sets the landmark weight, the robust rounds, the gap-end weight, the smoothing and "
                    "the slice correction; give it alone");
      r.makeExact();
    }
    r.fit.pass2.weight = r.fit.lsd.weight; // pass 2 holds the landmarks as LSD did, with its factorisation
    r.fem = !a->noFem;
    ProgressBar bar(global.quiet);
    OutputStage stage(a->out);
    const nlohmann::json s = runFit(r, stage, [&](double f, const std::string& w) { bar.update(w, f); });
    stage.commit();
    bar.finish();
    if (global.quiet)
      return;
    if (a->json)
      std::cout << s.dump(2) << "\n";
    else
      printFitSummary(s, a->out);
  });
}

} // namespace tagmesh::app
