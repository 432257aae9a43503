#include "FitPipeline.h"

#include "tagmesh/deformation/IsotropicRemeshing.h"
#include "tagmesh/deformation/LandmarkEmbedding.h"
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/SurfaceDistance.h"
#include "tagmesh/deformation/ThinPlateSpline.h"
#include "tagmesh/deformation/TriangleQuality.h"
#include "tagmesh/landmarks/LandmarkPointSets.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/MarkerTable.h"
#include "tagmesh/segmentation/Study.h"

#include <algorithm>
#include <chrono>

namespace tagmesh::app {
namespace {

double since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

nlohmann::json qualityJson(const TriangleMesh& m)
{
  const QualityStats q = qualityStats(radiusRatios(m));
  return {{"mean", q.mean}, {"min", q.min}, {"p5", q.p5}, {"median", q.p50}};
}

nlohmann::json distanceJson(const TriangleMesh& fitted, const TriangleMesh& truth)
{
  const SurfaceDistanceStats a = surfaceDistance(fitted, truth), b = surfaceDistance(truth, fitted);
  return {{"mean", 0.5 * (a.mean + b.mean)}, {"mean_to_truth", a.mean}, {"mean_from_truth", b.mean},
          {"hausdorff", std::max(a.hausdorff, b.hausdorff)}};
}

} // namespace

nlohmann::json runFit(const FitRequest& r, OutputStage& stage,
                      const std::function<void(double, const std::string&)>& progress)
{
  auto report = [&](double f, const std::string& what) {
    if (progress)
      progress(f, what);
  };
  nlohmann::json summary;
  nlohmann::json seconds;
  const auto t0 = std::chrono::steady_clock::now();

  // Contours of the fitted frame.
  std::vector<ContourPoint> contours;
  int frame = r.frame.value_or(0);
  if (!r.study.empty()) {
    auto t = std::chrono::steady_clock::now();
    const Study study = loadStudy(r.study, [&](double f) { report(0.05 * f, "reading"); });
    frame = r.frame.value_or(study.endDiastolicFrame);
    if (frame < 0 || frame >= study.frameCount())
      throw Error("--frame " + std::to_string(frame) + ": the study has frames 0 to " +
                  std::to_string(study.frameCount() - 1));
    const StudySegmentation seg = segmentStudy(study, r.segmentation,
                                               [&](double f, const std::string& what) { report(0.05 + 0.6 * f, what); });
    contours = seg.contours;
    writeContours(seg.contours, stage.path("contours.csv"));
    writeMarkers(seg.markers, stage.path("markers.csv"));
    writeMarkersVtp(seg.markers, stage.path("markers.vtp"));
    summary["study"] = std::filesystem::absolute(r.study).string();
    summary["end_diastolic_frame"] = seg.endDiastolicFrame;
    summary["end_systolic_frame"] = seg.endSystolicFrame;
    summary["markers"] = seg.markers.size();
    seconds["segmentation"] = since(t);
  } else {
    contours = readContours(r.contours);
    summary["contours"] = std::filesystem::absolute(r.contours).string();
  }
  summary["frame"] = frame;

  // The generic model, remeshed when its triangles are poor.
  report(0.66, "model");
  auto t = std::chrono::steady_clock::now();
  const TriangleMesh input = readTriangleMesh(r.model);
  TriangleMesh model = input;
  const double inputQuality = qualityStats(radiusRatios(input)).mean;
  const bool remeshed = r.remeshModel && inputQuality < 0.9;
  if (remeshed) {
    RemeshOptions ro;
    ro.targetVertices = std::max(1000, static_cast<int>(input.V.rows())); // same size, or enough for the LV
    model = isotropicRemesh(input, ro);
    writeTriangleMesh(model, stage.path("model_remeshed.vtp"));
  }
  seconds["model"] = since(t);
  summary["model"] = {{"file", std::filesystem::absolute(r.model).string()}, {"vertices", input.V.rows()},
                      {"quality", qualityJson(input)}, {"remeshed", remeshed}, {"fitted_vertices", model.V.rows()}};

  // Landmarks.
  report(0.7, "landmarks");
  t = std::chrono::steady_clock::now();
  const LandmarkSet lm = pairLandmarks(groupSliceContours(contours, frame), model.V, model.F, r.landmarks);
  writeLandmarks(lm.pairs, stage.path("landmarks.csv"));
  writeLandmarkPointSets(lm.pairs, stage.path("landmarks_image.vtp"), stage.path("landmarks_model.vtp"));
  const EmbeddedLandmarks emb = embedLandmarks(lm.pairs, model, "landmarks", 1e-6);
  seconds["landmarks"] = since(t);
  summary["landmarks"] = lm.pairs.size();

  // The 4-filter framework.
  report(0.75, "deformation");
  const SurfaceFit fit = fitSurface(model, emb.model, emb.image, r.fit);
  seconds["lso_pass1"] = fit.secondsPass1;
  seconds["global"] = fit.secondsGlobal;
  seconds["lsd"] = fit.secondsLsd;
  seconds["lso_pass2"] = fit.secondsPass2;
  writeTriangleMesh(fit.pass1, stage.path("pass1.vtp"));
  writeTriangleMesh(fit.aligned, stage.path("global.vtp"));
  writeTriangleMesh(fit.lsd, stage.path("lsd.vtp"));
  writeTriangleMesh(fit.fitted, stage.path("fitted.vtp"));
  const Eigen::VectorXd res = (surfacePointPositions(fit.landmarks, fit.fitted) - emb.image).rowwise().norm();
  summary["landmark_residual_mm"] = {{"mean", res.mean()}, {"max", res.maxCoeff()}};
  summary["quality"] = qualityJson(fit.fitted);

  // The baseline: thin-plate spline of the input model through the same landmarks.
  report(0.85, "thin-plate-spline baseline");
  t = std::chrono::steady_clock::now();
  const std::vector<SurfacePoint> onInput = embedOnSurface(surfacePointPositions(emb.model, model), input);
  const TriangleMesh tps = thinPlateSplineWarp(input, surfacePointPositions(onInput, input), emb.image);
  seconds["tps"] = since(t);
  writeTriangleMesh(tps, stage.path("tps.vtp"));
  summary["tps"] = {{"quality", qualityJson(tps)}};

  if (!r.truth.empty()) {
    report(0.9, "scoring");
    const TriangleMesh truth = readTriangleMesh(r.truth);
    summary["distance_to_truth_mm"] = distanceJson(fit.fitted, truth);
    summary["tps"]["distance_to_truth_mm"] = distanceJson(tps, truth);
    summary["truth"] = std::filesystem::absolute(r.truth).string();
  }
  seconds["total"] = since(t0);
  summary["seconds"] = seconds;
  writeFileAtomically(stage.path("summary.json"), summary.dump(2) + "\n");
  report(1.0, "done");
  return summary;
}

} // namespace tagmesh::app
