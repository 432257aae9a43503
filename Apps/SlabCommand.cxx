// `tagmesh slab-comparison`: the muscle-slab experiment (surface vs volume, single vs
// bi-Laplacian): the table of figures, the four deformed slabs side by side, and each as .vtu.
#include "Commands.h"
#include "MeshViews.h"

#include "tagmesh/deformation/FemExport.h"
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/SlabComparison.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/OutputStage.h"

#include <nlohmann/json.hpp>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <iostream>

namespace tagmesh::app {
namespace {

// The four slabs, one viewport each, seen from the front and slightly above.
void renderSlabs(const std::vector<SlabResult>& results, const std::filesystem::path& png)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  const int w = 400, h = 220;
  window->SetSize(w * static_cast<int>(results.size()), h);
  for (std::size_t k = 0; k < results.size(); ++k) {
    auto actor = meshActor(results[k].surface);
    auto renderer = vtkSmartPointer<vtkRenderer>::New();
    renderer->SetViewport(static_cast<double>(k) / results.size(), 0, static_cast<double>(k + 1) / results.size(), 1);
    renderer->SetBackground(1, 1, 1);
    renderer->AddActor(actor);
    vtkCamera* cam = renderer->GetActiveCamera();
    cam->SetFocalPoint(50, 15, 8);
    cam->SetPosition(50, -150, 60);
    cam->SetViewUp(0, 0, 1);
    cam->SetViewAngle(40);
    renderer->ResetCameraClippingRange();
    window->AddRenderer(renderer);
  }
  writeWindowPng(window, png);
}

} // namespace

void addSlabCommand(CLI::App& app, const GlobalOptions& global)
{
  auto* cmd = app.add_subcommand("slab-comparison",
                                 "The muscle-slab comparison: a 100 x 30 x 10 mm slab, short ends fixed, a central\n"
                                 "patch of its top pushed up; surface vs volume, single vs bi-Laplacian\n"
                                 "Example: tagmesh slab-comparison -o slab");
  struct Args {
    std::string out = "slab-comparison";
    SlabOptions o;
    bool json = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("-o,--output", a->out, "Output folder")->capture_default_str();
  cmd->add_option("--lift", a->o.lift, "Push of the top patch, mm")->check(CLI::Range(0.0, 100.0))->capture_default_str();
  cmd->add_option("--handle", a->o.handleHalfWidth, "Half width of the top patch, mm")
      ->check(CLI::Range(0.5, 15.0))
      ->capture_default_str();
  cmd->add_flag("--uniform-surface", a->o.uniformSurfaceWeights,
                "Surface methods with the uniform Laplacian instead of the cotangent one");
  cmd->add_flag("--json", a->json, "Print the table as JSON");
  cmd->callback([a, &global]() {
    const std::vector<SlabResult> results = slabComparison(a->o);
    OutputStage stage(a->out);
    nlohmann::json table = nlohmann::json::array();
    CsvTable csv({"method", "volume_change_percent", "bottom_lift_mm", "inverted_tets", "max_top_normal_angle_deg"});
    for (const SlabResult& r : results) {
      std::string file = r.method;
      std::replace(file.begin(), file.end(), ' ', '_');
      writeTetMeshVtu(r.tets, stage.path(file + ".vtu"));
      writeTriangleMesh(r.surface, stage.path(file + ".vtp"));
      table.push_back({{"method", r.method}, {"volume_change_percent", r.volumeChangePercent},
                       {"bottom_lift_mm", r.bottomLift}, {"inverted_tets", r.invertedTets},
                       {"max_top_normal_angle_deg", r.maxTopNormalAngleDeg}});
      csv.addRow({r.method, formatNumber(r.volumeChangePercent, 3), formatNumber(r.bottomLift, 3),
                  std::to_string(r.invertedTets), formatNumber(r.maxTopNormalAngleDeg, 2)});
    }
    csv.write(stage.path("slab_comparison.csv"));
    const bool rendered = canRender();
    if (rendered)
      renderSlabs(results, stage.path("slab_comparison.png"));
    stage.commit();
    if (global.quiet)
      return;
    if (a->json) {
      std::cout << table.dump(2) << "\n";
      return;
    }
    std::cout << "slab 100 x 30 x 10 mm, ends fixed, top patch " << formatNumber(2 * a->o.handleHalfWidth, 1)
              << " mm wide pushed up " << formatNumber(a->o.lift, 1) << " mm\n"
              << "method           volume change  bottom lift  inverted tets  max top normal angle\n";
    for (const SlabResult& r : results) {
      std::string m = r.method;
      m.resize(16, ' ');
      std::cout << m << " " << formatNumber(r.volumeChangePercent, 2) << " %       " << formatNumber(r.bottomLift, 2)
                << " mm      " << r.invertedTets << "              " << formatNumber(r.maxTopNormalAngleDeg, 1)
                << " deg\n";
    }
    std::cout << (rendered ? "pictures: " + (std::filesystem::path(a->out) / "slab_comparison.png").string()
                           : std::string("no picture: no X display (run under xvfb-run)"))
              << "; table: " << (std::filesystem::path(a->out) / "slab_comparison.csv").string() << "\n";
  });
}

} // namespace tagmesh::app
