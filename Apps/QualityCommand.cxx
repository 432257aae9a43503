// `tagmesh quality`: radius-ratio triangle quality of a mesh, with its histogram.
#include "Commands.h"

#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/QualityReport.h"
#include "tagmesh/deformation/SurfaceFolds.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"

#include <filesystem>
#include <iostream>

namespace tagmesh::app {

void addQualityCommand(CLI::App& app, const GlobalOptions& global)
{
  auto* cmd = app.add_subcommand("quality", "Triangle quality (radius ratio 2r/R, 1 = equilateral) of a mesh;\n"
                                            "writes the histogram as PREFIX.csv and PREFIX.png\n"
                                            "Example: tagmesh quality fit/fitted.vtp -o fitted_quality");
  auto mesh = std::make_shared<std::string>();
  auto prefix = std::make_shared<std::string>();
  auto bins = std::make_shared<int>(20);
  cmd->add_option("mesh", *mesh, "Mesh file")->required();
  cmd->add_option("-o,--output", *prefix, "Output prefix (default: <mesh name>_quality in this folder)");
  cmd->add_option("--bins", *bins, "Histogram bins")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->callback([mesh, prefix, bins, &global]() {
    const TriangleMesh m = readTriangleMesh(*mesh);
    const Eigen::VectorXd r = radiusRatios(m);
    const QualityStats q = qualityStats(r, *bins);
    const SurfaceFolds folds = surfaceFolds(m);
    const std::string p = prefix->empty() ? std::filesystem::path(*mesh).stem().string() + "_quality" : *prefix;
    const std::filesystem::path parent = std::filesystem::path(p).parent_path();
    std::error_code ec;
    if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
      throw Error("output folder " + parent.string() + " does not exist");
    const QualitySeries series = {{std::filesystem::path(*mesh).filename().string(), r}};
    writeQualityHistogramCsv(series, *bins, p + ".csv");
    writeQualityHistogramPng(series, *bins, p + ".png");
    if (global.quiet)
      return;
    std::cout << *mesh << ": " << m.F.rows() << " triangles, radius ratio mean " << formatNumber(q.mean, 4) << ", min "
              << formatNumber(q.min, 4) << ", 5% " << formatNumber(q.p5, 4) << ", median " << formatNumber(q.p50, 4)
              << ", 95% " << formatNumber(q.p95, 4) << ", max " << formatNumber(q.max, 4)
              << "\n  self-intersecting triangles: " << folds.selfIntersecting << ", below radius ratio "
              << formatNumber(folds.floor, 2) << ": " << folds.slivers << "\n  histogram: " << p
              << ".csv, " << p << ".png\n";
  });
}

} // namespace tagmesh::app
