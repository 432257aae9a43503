// `tagmesh build-model`: a generic model from the contours of a dense study (contours ->
// closed surface -> isotropic remeshing), with its quality.
#include "Commands.h"
#include "ProgressBar.h"

#include "tagmesh/deformation/IsotropicRemeshing.h"
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/MeshMeasures.h"
#include "tagmesh/deformation/SurfaceDistance.h"
#include "tagmesh/deformation/TriangleQuality.h"
#include "tagmesh/landmarks/ContourStackSurface.h"
#include "tagmesh/landmarks/ExternalContours.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/OutputStage.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>

namespace tagmesh::app {

void addBuildModelCommand(CLI::App& app, const GlobalOptions& global)
{
  auto* cmd = app.add_subcommand(
      "build-model", "A generic LV model from the endo/epi contours of a dense short-axis stack (plus long-axis\n"
                     "contours for base and apex): closed surface, then isotropic remeshing\n"
                     "Example: tagmesh phantom -o dense --sa-slices 20 --slice-gap 4.5 --frames 1\n"
                     "         tagmesh build-model --contours dense/truth/contours.csv -o model.vtp");
  struct Args {
    std::string contours, out, mapping, reference;
    int frame = 0;
    ContourStackOptions stack;
    RemeshOptions remesh;
    bool json = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--contours", a->contours, "Contour table of the dense stack (contours.csv or mapped, see --mapping)")
      ->required();
  cmd->add_option("-o,--output", a->out, "Model surface to write (.vtp .vtk .stl .obj .ply)")->required();
  cmd->add_option("--mapping", a->mapping, "JSON column/label/role mapping of a foreign contour table");
  cmd->add_option("--frame", a->frame, "Frame of the contours")->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--vertices", a->remesh.targetVertices, "Target vertex count")
      ->check(CLI::Range(50, 1000000))
      ->capture_default_str();
  cmd->add_option("--voxel", a->stack.voxel, "Grid spacing of the contour-to-surface step, mm")
      ->check(CLI::Range(0.1, 5.0))
      ->capture_default_str();
  cmd->add_option("--iterations", a->remesh.iterations, "Remeshing iterations")->check(CLI::Range(1, 50))->capture_default_str();
  cmd->add_option("--reference", a->reference, "A reference surface (e.g. the phantom's truth) to report the distance to");
  cmd->add_flag("--json", a->json, "Print the summary as JSON");
  cmd->callback([a, &global]() {
    refuseOutputOverInputs(a->out, {a->contours, a->mapping, a->reference});
    const auto t0 = std::chrono::steady_clock::now();
    ProgressBar bar(global.quiet);
    const std::filesystem::path out(a->out);
    std::error_code ec;
    if (!out.parent_path().empty() && !std::filesystem::is_directory(out.parent_path(), ec))
      throw Error("output folder " + out.parent_path().string() + " does not exist");
    const ContourColumns columns = a->mapping.empty() ? ContourColumns{} : readContourColumns(a->mapping);
    const auto slices = groupSliceContours(readExternalContours(a->contours, columns), a->frame, columns.roles);
    TriangleMesh surface;
    bar.update("surface from contours", 0.05);
    contourStackSurface(slices, a->stack, surface.V, surface.F);
    bar.update("remeshing", 0.3);
    const TriangleMesh model = isotropicRemesh(surface, a->remesh);
    bar.update("quality", 0.95);
    const MeshTopology topo = meshTopology(model);
    if (!topo.closedManifold())
      throw Error("build-model: the remeshed surface is not a closed manifold (" + std::to_string(topo.boundaryEdges) +
                  " boundary, " + std::to_string(topo.nonManifoldEdges) + " non-manifold edges)");
    const QualityStats q = qualityStats(radiusRatios(model));
    nlohmann::json summary = {{"contours", a->contours},
                              {"model", a->out},
                              {"vertices", model.V.rows()},
                              {"triangles", model.F.rows()},
                              {"closed_manifold", topo.closedManifold()},
                              {"components", topo.components},
                              {"enclosed_volume_ml", enclosedVolume(model) / 1000},
                              {"radius_ratio", {{"mean", q.mean}, {"min", q.min}, {"p5", q.p5}}}};
    if (!a->reference.empty()) {
      const TriangleMesh ref = readTriangleMesh(a->reference);
      const SurfaceDistanceStats d = surfaceDistance(model, ref);
      const SurfaceDistanceStats back = surfaceDistance(ref, model);
      summary["distance_to_reference_mm"] = {{"mean", d.mean}, {"mean_from_reference", back.mean}, {"hausdorff", d.hausdorff}};
    }
    writeTriangleMesh(model, out);
    bar.finish();
    summary["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (global.quiet)
      return;
    if (a->json) {
      std::cout << summary.dump(2) << "\n";
      return;
    }
    std::cout << "model " << a->out << ": " << model.V.rows() << " vertices, " << model.F.rows()
              << " triangles, closed manifold, " << formatNumber(enclosedVolume(model) / 1000, 1)
              << " mL; radius ratio mean " << formatNumber(q.mean, 3) << ", min " << formatNumber(q.min, 3);
    if (summary.contains("distance_to_reference_mm"))
      std::cout << "; distance to reference mean " << formatNumber(summary["distance_to_reference_mm"]["mean"].get<double>(), 3)
                << " mm, Hausdorff " << formatNumber(summary["distance_to_reference_mm"]["hausdorff"].get<double>(), 2)
                << " mm";
    std::cout << "\n";
  });
}

} // namespace tagmesh::app
