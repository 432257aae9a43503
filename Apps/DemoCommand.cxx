// `tagmesh demo`: the end-to-end run on ExampleData. Today it reads the study through both
// of its front doors (DICOM and NIfTI) and checks they agree, loads the generic model and
// the ground truth, draws the slices with their true contours and markers, and prints a
// summary. Each later stage (segmentation, landmarks, deformation, export) joins here.
#include "Commands.h"
#include "ProgressBar.h"

#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/MeshMeasures.h"
#include "tagmesh/segmentation/ContourTable.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/MarkerTable.h"
#include "tagmesh/segmentation/OutputStage.h"
#include "tagmesh/segmentation/SliceImageIO.h"
#include "tagmesh/segmentation/SliceOverlay.h"
#include "tagmesh/segmentation/StudyManifest.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <unistd.h>

namespace fs = std::filesystem;

namespace tagmesh::app {
namespace {

fs::path defaultExampleData()
{
  // Installed: <prefix>/bin/tagmesh -> <prefix>/share/tagmesh/ExampleData; else the source tree.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share/tagmesh/ExampleData";
    if (fs::is_directory(installed, ec))
      return installed;
  }
  return TAGMESH_EXAMPLE_DATA_DIR;
}

double seconds(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int countFrameMarkers(const std::vector<MarkerPoint>& markers, int frame)
{
  int n = 0;
  for (const auto& m : markers)
    n += m.frame == frame;
  return n;
}

} // namespace

void addDemoCommand(CLI::App& app, const GlobalOptions& global)
{
  auto* cmd = app.add_subcommand("demo", "Run TagMesh end to end on ExampleData and print a summary\n"
                                         "Example: tagmesh demo -o demo-output");
  struct Args {
    std::string out = "tagmesh-demo";
    std::string data;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("-o,--output", args->out, "Output folder")->capture_default_str();
  cmd->add_option("--data", args->data, "ExampleData folder (default: the installed or source copy)");
  cmd->add_flag("--json", args->json, "Print the summary as JSON");
  cmd->callback([args, &global]() {
    const auto t0 = std::chrono::steady_clock::now();
    const fs::path data = args->data.empty() ? defaultExampleData() : fs::path(args->data);
    const fs::path studyDir = data / "study";
    const StudyManifest study = readStudyManifest(studyDir);
    const TriangleMesh model = readTriangleMesh(data / "lv_model.vtp");
    const std::vector<ContourPoint> contours = readContours(studyDir / "truth/contours.csv");
    const std::vector<MarkerPoint> markers = readMarkers(studyDir / "truth/markers.csv");
    ProgressBar bar(global.quiet);
    OutputStage stage(args->out);

    nlohmann::json summary;
    summary["study"] = fs::absolute(studyDir).string();
    nlohmann::json slices = nlohmann::json::array();
    int frames = 0;
    double maxGeometryDiff = 0;
    bool pixelsEqual = true;
    for (std::size_t s = 0; s < study.slices.size(); ++s) {
      const StudySlice& sl = study.slices[s];
      bar.update("reading " + sl.name, static_cast<double>(s) / study.slices.size());
      const SliceImage dicom = readDicomSeries(studyDir / sl.dicom);
      const SliceImage nifti = readSliceVolume(studyDir / sl.file);
      if (dicom.frameCount() != nifti.frameCount())
        throw Error(sl.name + ": DICOM has " + std::to_string(dicom.frameCount()) + " frames, NIfTI " +
                    std::to_string(nifti.frameCount()));
      const SliceGeometry &a = dicom.geometry, &b = nifti.geometry;
      maxGeometryDiff = std::max({maxGeometryDiff, (a.origin - b.origin).norm(),
                                  (a.rowDirection - b.rowDirection).norm(), (a.columnDirection - b.columnDirection).norm(),
                                  std::abs(a.columnSpacing - b.columnSpacing), std::abs(a.thickness - b.thickness)});
      pixelsEqual = pixelsEqual && dicom.frames == nifti.frames;
      frames = std::max(frames, dicom.frameCount());
      // End-diastole and end-systole pictures with the true contours and markers.
      int es = 0;
      for (int f = 0; f < dicom.frameCount(); ++f)
        if (dicom.triggerTimes[f] <= 0.35 * study.rrInterval + 1e-6)
          es = f;
      for (int f : {study.endDiastolicFrame, es}) {
        OverlayOptions ov;
        ov.title = sl.name + " frame " + std::to_string(f) + (f == es ? " (ES)" : " (ED)");
        const std::string name = "slices/" + sl.name + "_f" + (f < 10 ? "0" : "") + std::to_string(f) + ".png";
        writeSliceOverlay(dicom, f, sl.name, contours, markers, stage.path(name), ov);
      }
      slices.push_back({{"name", sl.name},
                        {"role", toString(sl.role)},
                        {"frames", dicom.frameCount()},
                        {"size", {a.columns, a.rows}},
                        {"pixel_mm", a.columnSpacing},
                        {"thickness_mm", a.thickness}});
    }
    bar.finish();
    const MeshTopology topo = meshTopology(model);
    summary["slices"] = slices;
    summary["frames"] = frames;
    summary["dicom_vs_nifti"] = {{"max_geometry_difference", maxGeometryDiff}, {"pixels_identical", pixelsEqual}};
    summary["model"] = {{"vertices", model.V.rows()},
                        {"triangles", model.F.rows()},
                        {"closed_manifold", topo.closedManifold()},
                        {"components", topo.components},
                        {"euler_characteristic", topo.eulerCharacteristic},
                        {"volume_ml", enclosedVolume(model) / 1000.0}};
    std::set<long> ids;
    for (const auto& m : markers)
      ids.insert(m.id);
    summary["truth"] = {{"contour_points", contours.size()},
                        {"marker_rows", markers.size()},
                        {"marker_ids", ids.size()},
                        {"markers_ed", countFrameMarkers(markers, study.endDiastolicFrame)}};
    std::ifstream subjectFile(studyDir / "truth/subject.json");
    if (subjectFile) {
      const auto subj = nlohmann::json::parse(subjectFile, nullptr, false);
      if (subj.is_object() && subj.contains("cavity_volume_ml")) {
        const auto cav = subj["cavity_volume_ml"].get<std::vector<double>>();
        const double ed = cav.front(), es = *std::min_element(cav.begin(), cav.end());
        summary["truth"]["cavity_ed_ml"] = ed;
        summary["truth"]["cavity_es_ml"] = es;
        summary["truth"]["ejection_fraction"] = 1 - es / ed;
        summary["truth"]["myocardium_ml"] = subj.value("myocardial_volume_ml", 0.0);
      }
    }
    summary["seconds"] = seconds(t0);
    writeFileAtomically(stage.path("summary.json"), summary.dump(2) + "\n");
    stage.commit();

    if (global.quiet)
      return;
    if (args->json) {
      std::cout << summary.dump(2) << "\n";
      return;
    }
    const auto& tr = summary["truth"];
    std::cout << "TagMesh demo on " << studyDir.string() << "\n"
              << "  study: " << study.slices.size() << " slices x " << frames << " frames; DICOM and NIfTI agree"
              << (pixelsEqual ? "" : " in geometry only") << " (geometry within "
              << formatNumber(maxGeometryDiff, 6) << " mm)\n"
              << "  generic model: " << model.V.rows() << " vertices, " << model.F.rows() << " triangles, "
              << (topo.closedManifold() ? "closed manifold" : "NOT closed") << ", "
              << formatNumber(enclosedVolume(model) / 1000.0, 1) << " mL\n"
              << "  ground truth: " << markers.size() << " marker rows (" << ids.size() << " ids, "
              << tr["markers_ed"].get<int>() << " at ED), " << contours.size() << " contour points\n";
    if (tr.contains("cavity_ed_ml"))
      std::cout << "  true LV: ED cavity " << formatNumber(tr["cavity_ed_ml"].get<double>(), 1) << " mL, ES "
                << formatNumber(tr["cavity_es_ml"].get<double>(), 1) << " mL, EF "
                << formatNumber(100 * tr["ejection_fraction"].get<double>(), 1) << "%, myocardium "
                << formatNumber(tr["myocardium_ml"].get<double>(), 1) << " mL\n";
    std::cout << "  pictures: " << (fs::path(args->out) / "slices").string() << "/*.png; summary: "
              << (fs::path(args->out) / "summary.json").string() << " (" << formatNumber(seconds(t0), 1) << " s)\n";
  });
}

} // namespace tagmesh::app
