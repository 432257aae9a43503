// `tagmesh demo`: `tagmesh fit` on ExampleData's study with the generic model, scored against
// the phantom's true surface, with pictures of every slice at end-diastole and end-systole
// (the contours and markers found), report.html and a summary printed at the end.
#include "Commands.h"
#include "FitPipeline.h"
#include "ProgressBar.h"

#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/StudyManifest.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;

namespace tagmesh::app {

void printFitSummary(const nlohmann::json& s, const std::string& out);

void addDemoCommand(CLI::App& app, const GlobalOptions& global)
{
  auto* cmd = app.add_subcommand("demo", "Run TagMesh end to end on ExampleData (tagmesh fit, scored against the\n"
                                         "phantom's truth) and print a summary\n"
                                         "Example: tagmesh demo -o demo-output");
  struct Args {
    std::string out = "tagmesh-demo";
    std::string data, model;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("-o,--output", args->out, "Output folder")->capture_default_str();
  cmd->add_option("--data", args->data, "ExampleData folder (default: the installed or source copy)");
  cmd->add_option("--model", args->model, "Generic model (default: ExampleData/lv_model.vtp)");
  cmd->add_flag("--json", args->json, "Print the summary as JSON");
  cmd->callback([args, &global]() {
    const fs::path data = args->data.empty() ? exampleDataDir() : fs::path(args->data);
    FitRequest r;
    r.study = data / "study";
    r.model = args->model.empty() ? data / "lv_model.vtp" : fs::path(args->model);
    const StudyManifest study = readStudyManifest(r.study); // runFit reads the images
    const int ed = study.endDiastolicFrame;
    r.truth = data / "study/truth" / ((ed < 10 ? "surface_f0" : "surface_f") + std::to_string(ed) + ".vtp");
    if (!fs::exists(r.truth))
      throw Error(r.truth.string() + ": the demo needs the phantom's true surface");
    ProgressBar bar(global.quiet);
    OutputStage stage(args->out);
    const nlohmann::json s = runFit(r, stage, [&](double f, const std::string& w) { bar.update(w, f); });
    stage.commit();
    bar.finish();
    if (global.quiet)
      return;
    if (args->json) {
      std::cout << s.dump(2) << "\n";
      return;
    }
    std::cout << "TagMesh demo on " << r.study.string() << " (" << study.slices.size() << " slices x "
              << (study.slices.empty() ? 0 : study.slices.front().frames) << " frames), model " << r.model.string()
              << "\n";
    printFitSummary(s, args->out);
    std::cout << "  report: " << (fs::path(args->out) / "report.html").string() << "; pictures: "
              << (fs::path(args->out) / "slices").string() << "/*.png; summary: "
              << (fs::path(args->out) / "summary.json").string() << "\n";
  });
}

} // namespace tagmesh::app
