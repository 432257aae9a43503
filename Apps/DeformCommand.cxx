// `tagmesh deform`: fit a model surface to paired landmarks (the 4-filter framework, or the
// TPS baseline) and write each stage's mesh.
#include "Commands.h"
#include "FitPipeline.h"

#include "tagmesh/deformation/LandmarkEmbedding.h"
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/SurfaceDistance.h"
#include "tagmesh/deformation/SurfaceFit.h"
#include "tagmesh/deformation/ThinPlateSpline.h"
#include "tagmesh/deformation/TriangleQuality.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/OutputStage.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <iostream>

namespace tagmesh::app {

void addDeformCommand(CLI::App& app, const GlobalOptions& global)
{
  auto* cmd = app.add_subcommand("deform", "Fit a model surface to paired landmarks: global similarity, LSO, LSD, LSO\n"
                                           "(or the thin-plate-spline baseline); writes every stage's mesh\n"
                                           "Example: tagmesh deform --model lv_model.vtp --landmarks landmarks.csv -o fit");
  struct Args {
    std::string model, landmarks, out, method = "lsd", target = "cotangent";
    SurfaceFitOptions o;
    double tolerance = 0.5;
    bool json = false, noSliding = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--model", a->model, "Model surface (.vtp .vtk .stl .obj .ply)")->required();
  cmd->add_option("--landmarks", a->landmarks, "landmarks.csv (docs/formats.md)")->required();
  cmd->add_option("-o,--output", a->out, "Output folder")->required();
  cmd->add_option("--method", a->method, "lsd (4-filter framework) or tps (baseline)")
      ->check(CLI::IsMember({"lsd", "tps"}))
      ->capture_default_str();
  cmd->add_option("--lso-target", a->target, "LSO target: cotangent, normal or zero")
      ->check(CLI::IsMember({"cotangent", "normal", "zero"}))
      ->capture_default_str();
  cmd->add_option("--lso-stride", a->o.pass1Stride, "LSO pass 1: anchor every n-th vertex")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--feature-angle", a->o.pass1.featureAngle, "Keep creases sharper than this (degrees, 0 = off)")
      ->check(CLI::Range(0.0, 180.0))
      ->capture_default_str();
  cmd->add_flag("--no-sliding", a->noSliding, "lsd: keep the model landmarks where they are (no sliding before LSD)");
  cmd->add_option("--landmark-weight", a->o.lsd.weight, "Landmark weight of LSD and LSO pass 2")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--lsd-iterations", a->o.lsd.iterations, "LSD rotation re-estimations")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cmd->add_option("--max-offset", a->tolerance, "Largest allowed distance of a model landmark from the model, mm")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--json", a->json, "Print the summary as JSON");
  cmd->callback([a, &global]() {
    refuseOutputOverInputs(a->out, {a->model, a->landmarks});
    const LsoTarget target = a->target == "zero" ? LsoTarget::Zero
                             : a->target == "normal" ? LsoTarget::NormalProjected
                                                     : LsoTarget::CotangentNormals;
    a->o.pass1.target = a->o.pass2.target = target;
    a->o.pass2.featureAngle = a->o.pass1.featureAngle;
    a->o.pass2.weight = a->o.lsd.weight;
    const TriangleMesh model = readTriangleMesh(a->model);
    const EmbeddedLandmarks lm = embedLandmarks(readLandmarks(a->landmarks), model, a->landmarks, a->tolerance);
    OutputStage stage(a->out);
    nlohmann::json summary = {{"model", a->model}, {"landmarks", lm.model.size()}, {"method", a->method}};
    const auto t0 = std::chrono::steady_clock::now();
    TriangleMesh fitted;
    std::vector<SurfacePoint> onFitted = lm.model;
    if (a->method == "tps") {
      const TriangleMesh pass1 = prepareSurfaceFit(model, a->o).pass1;
      onFitted = embedOnSurface(surfacePointPositions(lm.model, model), pass1);
      fitted = thinPlateSplineWarp(pass1, surfacePointPositions(onFitted, pass1), lm.image);
      writeTriangleMesh(pass1, stage.path("pass1.vtp"));
      writeTriangleMesh(fitted, stage.path("tps.vtp"));
    } else {
      a->o.slide = !a->noSliding;
      SurfaceFitOptions o = a->o;
      o.landmarkWeights = lm.weight; // the table's weight column (1 without it)
      const SurfaceFit fit = fitSurface(model, lm.model, lm.image, o);
      fitted = fit.fitted;
      onFitted = fit.landmarks;
      writeTriangleMesh(fit.pass1, stage.path("pass1.vtp"));
      writeTriangleMesh(fit.aligned, stage.path("global.vtp"));
      writeTriangleMesh(fit.lsd, stage.path("lsd.vtp"));
      summary["seconds"] = {{"lso_pass1", fit.secondsPass1},
                            {"global", fit.secondsGlobal},
                            {"sliding", fit.secondsSliding},
                            {"lsd", fit.secondsLsd},
                            {"lso_pass2", fit.secondsPass2}};
      summary["landmark_slide_mm"] = fit.meanSlide;
      summary["global"] = {{"scale", fit.global.scale},
                           {"translation", {fit.global.translation[0], fit.global.translation[1], fit.global.translation[2]}}};
    }
    summary["seconds_total"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    writeTriangleMesh(fitted, stage.path("fitted.vtp"));
    const Eigen::VectorXd res = (surfacePointPositions(onFitted, fitted) - lm.image).rowwise().norm();
    summary["landmark_residual_mm"] = {{"mean", res.mean()}, {"max", res.maxCoeff()}};
    summary["quality_input"] = qualityJson(model);
    summary["quality_fitted"] = qualityJson(fitted);
    writeFileAtomically(stage.path("deform.json"), summary.dump(2) + "\n");
    stage.commit();
    if (global.quiet)
      return;
    if (a->json) {
      std::cout << summary.dump(2) << "\n";
      return;
    }
    const auto& qf = summary["quality_fitted"];
    const auto& qi = summary["quality_input"];
    std::cout << "fitted " << a->model << " to " << lm.model.size() << " landmarks (" << a->method << ") in "
              << formatNumber(1000 * summary["seconds_total"].get<double>(), 1) << " ms -> " << a->out
              << "/fitted.vtp\n  radius ratio mean " << formatNumber(qf["mean"].get<double>(), 3) << ", min "
              << formatNumber(qf["min"].get<double>(), 3) << " (input " << formatNumber(qi["mean"].get<double>(), 3)
              << ", " << formatNumber(qi["min"].get<double>(), 3) << "); landmark residual max "
              << formatNumber(res.maxCoeff(), 4) << " mm\n";
  });
}

} // namespace tagmesh::app
