#include "FitPipeline.h"
#include "SliceFit.h"
#include "SliceRealignment.h"
#include "CrossValidation.h"
#include "SliceConfidenceJson.h"
#include "HtmlReport.h"
#include "MeshViews.h"

#include "tagmesh/deformation/FemExport.h"
#include "tagmesh/deformation/FoldFreeFit.h"
#include "tagmesh/deformation/IsotropicRemeshing.h"
#include "tagmesh/deformation/LandmarkEmbedding.h"
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/MeshMeasures.h"
#include "tagmesh/deformation/SurfaceValidation.h"
#include "tagmesh/deformation/QualityReport.h"
#include "tagmesh/deformation/SurfaceDistance.h"
#include "tagmesh/deformation/TetEmbedding.h"
#include "tagmesh/deformation/ThinPlateSpline.h"
#include "tagmesh/deformation/TriangleQuality.h"
#include "tagmesh/deformation/ValenceThreeRemoval.h"
#include "tagmesh/landmarks/CentreLineAlignment.h"
#include "tagmesh/landmarks/ContourSmoothing.h"
#include "tagmesh/landmarks/LandmarkPointSets.h"
#include "tagmesh/landmarks/LVFrame.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/PointSetVtp.h"
#include "tagmesh/segmentation/SliceOverlay.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/MarkerTable.h"
#include "tagmesh/segmentation/Study.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <set>

namespace tagmesh::app {
namespace {

/// Takes the unsure slices' contours and markers out of the fit (marking each "used": false);
/// refuses when no contour is left.
void leaveOutUnsureSlices(nlohmann::json& unsure, std::vector<ContourPoint>& contours, std::vector<MarkerPoint>& markers)
{
  std::set<std::string> names;
  for (auto& u : unsure) {
    names.insert(u["name"].get<std::string>());
    u["used"] = false;
  }
  if (names.empty())
    return;
  auto named = [&](const auto& p) { return names.count(p.slice) > 0; };
  contours.erase(std::remove_if(contours.begin(), contours.end(), named), contours.end());
  markers.erase(std::remove_if(markers.begin(), markers.end(), named), markers.end());
  if (contours.empty())
    throw Error("fit: the segmentation is unsure of every slice with contours (" + unsureSlicesText(unsure) +
                "); check segment's pictures, or pass --use-unsure-slices to fit them anyway");
}

/// How far a surface's cuts by the slice planes lie from the slices' contours.
nlohmann::json contourDistanceJson(const TriangleMesh& surface, const std::vector<PlaneContours>& contours)
{
  const ContourDistance d = contourDistance(surface, contours);
  return {{"mean", d.mean}, {"max", d.max}, {"cut_points", d.points}};
}

nlohmann::json foldsJson(const SurfaceFolds& f)
{
  return {{"self_intersecting_triangles", f.selfIntersecting}, {"flipped_triangles", f.flipped},
          {"slivers", f.slivers}, {"sliver_floor", f.floor}, {"min_radius_ratio", f.minRadiusRatio}};
}

nlohmann::json sliceCorrectionJson(const SliceAlignment& a)
{
  nlohmann::json shifts = nlohmann::json::array();
  double largest = 0;
  for (const SliceShift& s : a.shifts) {
    shifts.push_back({{"slice", s.slice}, {"shift_mm", {s.shift.x(), s.shift.y(), s.shift.z()}},
                      {"length_mm", s.shift.norm()}, {"crossings", s.crossings}});
    largest = std::max(largest, s.shift.norm());
  }
  nlohmann::json j = {{"method", a.method}, {"crossings", a.crossings}, {"rms_before_mm", a.rmsBefore}, {"rms_after_mm", a.rmsAfter},
                      {"largest_shift_mm", largest}, {"slices", shifts}};
  if (!a.skipped.empty())
    j["skipped"] = a.skipped;
  return j;
}

// The realignment's moves added to the crossings' shifts, and its rounds.
void addRealignment(nlohmann::json& correction, const SliceRealignment& ra)
{
  double largest = 0;
  for (auto& e : correction["slices"]) {
    const auto it = ra.shifts.find(e["slice"].get<std::string>());
    Eigen::Vector3d x(e["shift_mm"][0], e["shift_mm"][1], e["shift_mm"][2]);
    if (it != ra.shifts.end())
      x += it->second;
    e["shift_mm"] = {x.x(), x.y(), x.z()};
    e["length_mm"] = x.norm();
    largest = std::max(largest, x.norm());
  }
  correction["largest_shift_mm"] = largest;
  correction["realignment"] = {{"rounds", ra.rounds}, {"last_largest_move_mm", ra.lastLargestMm}};
}

double since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

nlohmann::json distanceJson(const TriangleMesh& fitted, const TriangleMesh& truth)
{
  const SurfaceDistanceStats a = surfaceDistance(fitted, truth), b = surfaceDistance(truth, fitted);
  return {{"mean", 0.5 * (a.mean + b.mean)}, {"mean_to_truth", a.mean}, {"mean_from_truth", b.mean},
          {"hausdorff", std::max(a.hausdorff, b.hausdorff)}};
}

// Material markers of every frame embedded by their end-diastolic (material) position in the
// tet mesh and on the fitted surface: markers_fem.csv and markers_fem.vtp, one row per marker
// row. Returns the summary of the embedding.
nlohmann::json embedMarkers(const std::vector<MarkerPoint>& markers, int edFrame, const TetMesh& tets,
                            const TriangleMesh& surface, OutputStage& stage)
{
  std::map<long, Eigen::Vector3d> ed;
  std::map<long, std::string> kind;
  for (const MarkerPoint& m : markers)
    if (m.frame == edFrame) {
      ed[m.id] = m.x;
      kind[m.id] = m.kind;
    }
  Eigen::MatrixX3d P(static_cast<Eigen::Index>(ed.size()), 3);
  std::vector<long> ids;
  for (const auto& [id, x] : ed) {
    P.row(static_cast<Eigen::Index>(ids.size())) = x.transpose();
    ids.push_back(id);
  }
  const std::vector<TetPoint> inTet = embedInTets(tets, P);
  const std::vector<SurfacePoint> onSurface = embedOnSurface(P, surface);
  const Eigen::MatrixX3d closest = surfacePointPositions(onSurface, surface);
  std::map<long, std::size_t> row;
  for (std::size_t k = 0; k < ids.size(); ++k)
    row[ids[k]] = k;
  CsvTable t({"id", "slice", "frame", "i", "j", "kind", "x", "y", "z", "tet", "b0", "b1", "b2", "b3", "triangle",
              "bary_u", "bary_v", "surface_distance"});
  std::vector<Eigen::Vector3d> pts;
  std::vector<IntPointArray> arrays{{"id", {}}, {"frame", {}}, {"tet", {}}, {"triangle", {}}};
  int outside = 0, noEd = 0, gridIds = 0, gridOutside = 0;
  double farthest = 0;
  for (const MarkerPoint& m : markers) {
    const auto it = row.find(m.id);
    TetPoint tp;
    SurfacePoint sp;
    double dist = -1;
    if (it != row.end()) {
      tp = inTet[it->second];
      sp = onSurface[it->second];
      dist = (closest.row(static_cast<Eigen::Index>(it->second)) - P.row(static_cast<Eigen::Index>(it->second))).norm();
    }
    t.addRow({std::to_string(m.id), m.slice, std::to_string(m.frame), std::to_string(m.i), std::to_string(m.j), m.kind,
              formatNumber(m.x.x(), 4), formatNumber(m.x.y(), 4), formatNumber(m.x.z(), 4), std::to_string(tp.tet),
              formatNumber(tp.bary[0], 9), formatNumber(tp.bary[1], 9), formatNumber(tp.bary[2], 9),
              formatNumber(tp.bary[3], 9), std::to_string(sp.triangle), formatNumber(sp.u, 9), formatNumber(sp.v, 9),
              formatNumber(dist, 4)});
    pts.push_back(m.x);
    arrays[0].values.push_back(m.id);
    arrays[1].values.push_back(m.frame);
    arrays[2].values.push_back(tp.tet);
    arrays[3].values.push_back(sp.triangle);
  }
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const bool grid = kind[ids[k]] == "grid";
    gridIds += grid;
    if (inTet[k].tet < 0) {
      ++outside;
      gridOutside += grid;
      farthest = std::max(farthest, inTet[k].outside);
    }
  }
  for (const MarkerPoint& m : markers)
    noEd += !ed.count(m.id) && m.frame != edFrame;
  t.write(stage.path("markers_fem.csv"));
  writePointSetVtp(stage.path("markers_fem.vtp"), pts, arrays);
  return {{"ids", ids.size()}, {"rows", markers.size()}, {"inside_tets", ids.size() - outside},
          {"outside_tets", outside}, {"grid_ids", gridIds}, {"grid_outside_tets", gridOutside},
          {"farthest_outside_mm", farthest}, {"rows_without_ed_position", noEd}};
}

} // namespace

nlohmann::json qualityJson(const TriangleMesh& m)
{
  const QualityStats q = qualityStats(radiusRatios(m));
  return {{"mean", q.mean}, {"min", q.min}, {"p5", q.p5}, {"median", q.p50}};
}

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
  std::vector<MarkerPoint> markers;
  // The request with what the contours' source adds to it (a guide-point file's roles, apex, valve).
  FitRequest request = r;
  std::vector<ReportImage> slicePictures;
  int edFrame = 0;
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
    markers = seg.markers;
    edFrame = seg.endDiastolicFrame;
    // Pictures of what was found, at end-diastole and end-systole.
    for (std::size_t s = 0; s < study.slices.size(); ++s)
      for (int f : {seg.endDiastolicFrame, seg.endSystolicFrame}) {
        const StudyImage& sl = study.slices[s];
        const std::optional<SliceConfidence>& confidence = seg.slices[s].confidence;
        OverlayOptions ov;
        ov.title = sl.name + " frame " + std::to_string(f) + (f == seg.endDiastolicFrame ? " (ED)" : " (ES)");
        if (confidence && confidence->value() < kLowConfidence)
          ov.title += " - unsure";
        const std::string name = "slices/" + sl.name + "_f" + (f < 10 ? "0" : "") + std::to_string(f) + ".png";
        writeSliceOverlay(sl.image, f, sl.name, seg.contours, seg.markers, stage.path(name), ov);
        slicePictures.push_back({ov.title, stage.path(name)});
      }
    writeContours(seg.contours, stage.path("contours.csv"));
    writeMarkers(seg.markers, stage.path("markers.csv"));
    writeMarkersVtp(seg.markers, stage.path("markers.vtp"));
    summary["study"] = std::filesystem::absolute(r.study).string();
    summary["end_diastolic_frame"] = seg.endDiastolicFrame;
    summary["end_systolic_frame"] = seg.endSystolicFrame;
    summary["markers"] = seg.markers.size();
    summary["unsure_slices"] = unsureSlicesJson(seg);
    if (!r.useUnsureSlices)
      leaveOutUnsureSlices(summary["unsure_slices"], contours, markers);
    else
      for (auto& u : summary["unsure_slices"])
        u["used"] = true;
    seconds["segmentation"] = since(t);
  } else if (r.guidePoints) {
    const GuidePoints gp = readGuidePoints(r.contours, r.sliceInfo);
    contours = gp.contours;
    frame = r.frame.value_or(gp.firstFrame);
    for (const auto& [slice, role] : gp.roles)
      request.columns.roles.emplace(slice, role);
    const auto apex = gp.apex.find(frame);
    if (apex != gp.apex.end()) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const Eigen::Vector3d& x : apex->second)
        mean += x / static_cast<double>(apex->second.size());
      request.landmarks.apexPoint = mean;
    }
    const auto valve = gp.mitralValve.find(frame);
    if (valve != gp.mitralValve.end())
      request.valvePoints = valve->second;
    summary["contours"] = std::filesystem::absolute(r.contours).string();
    summary["guide_points"] = {{"slice_info", std::filesystem::absolute(r.sliceInfo).string()},
                               {"apex_point", request.landmarks.apexPoint.has_value()},
                               {"mitral_valve_points", request.valvePoints.size()},
                               {"left_out_types", gp.leftOut}};
  } else {
    contours = readExternalContours(r.contours, r.columns);
    summary["contours"] = std::filesystem::absolute(r.contours).string();
  }
  summary["frame"] = frame;

  // The generic model, remeshed when its triangles are poor.
  report(0.66, "model");
  auto t = std::chrono::steady_clock::now();
  const TriangleMesh input = readTriangleMesh(r.model);
  requireClosedSurface(input, r.model.string());
  TriangleMesh model = input;
  const double inputQuality = qualityStats(radiusRatios(input)).mean;
  const bool remeshed = r.remeshModel && inputQuality < 0.9;
  if (remeshed) {
    RemeshOptions ro;
    ro.targetVertices = std::max(1000, static_cast<int>(input.V.rows())); // same size, or enough for the LV
    model = isotropicRemesh(input, ro);
    writeTriangleMesh(model, stage.path("model_remeshed.vtp"));
  }
  // Valence-3 vertices are caps that LSD would carry into the fit as spikes.
  int valenceThree = 0;
  if (r.remeshModel) {
    ValenceThreeRemoval v3 = removeValenceThreeVertices(model);
    valenceThree = v3.removed;
    if (v3.removed) {
      model = std::move(v3.mesh);
      writeTriangleMesh(model, stage.path(remeshed ? "model_remeshed.vtp" : "model_cleaned.vtp"));
    }
  }
  seconds["model"] = since(t);
  summary["model"] = {{"file", std::filesystem::absolute(r.model).string()}, {"vertices", input.V.rows()},
                      {"quality", qualityJson(input)}, {"remeshed", remeshed}, {"valence3_removed", valenceThree},
                      {"fitted_vertices", model.V.rows()}};

  // Landmarks.
  report(0.7, "landmarks");
  t = std::chrono::steady_clock::now();
  const std::vector<SliceContours> given = groupSliceContours(contours, frame, request.columns.roles);
  std::vector<SliceContours> slices = given, reference = given;
  for (SliceContours& s : slices)
    for (Eigen::MatrixX3d* c : {&s.endo, &s.epi})
      *c = smoothContour(*c, s.closed(), r.contourSmoothing);
  bool misregistered = false; // the crossings saw breath-hold shifts: refine them against the fit
  if (r.sliceCorrection) {
    const SliceAlignment a = hasLongAxis(slices) ? estimateSliceShifts(slices, r.alignment) : shiftsToCentreLine(slices);
    slices = shiftSlices(slices, a);
    reference = shiftSlices(given, a);
    summary["slice_correction"] = sliceCorrectionJson(a);
    misregistered = a.method == "crossings" && a.rmsBefore - a.rmsAfter >= r.realignment.minCrossingGainMm;
  }
  const double contoursSeconds = since(t); // smoothing and slice correction
  const PreparedModel prepared = prepareSurfaceFit(model, r.fit);
  if (misregistered && r.realignment.maxRounds > 0) {
    report(0.72, "slice realignment");
    const auto t0 = std::chrono::steady_clock::now();
    const SliceRealignment ra = realignToFit(slices, prepared, request, r.realignment);
    seconds["realignment"] = since(t0);
    SliceAlignment moved;
    for (const auto& [slice, shift] : ra.shifts)
      moved.shifts.push_back({slice, shift, 0});
    slices = ra.slices;
    reference = shiftSlices(reference, moved);
    addRealignment(summary["slice_correction"], ra);
  }
  report(0.75, "deformation");
  const SliceFit sf = fitSlices(slices, prepared, request);
  const LandmarkSet& lm = sf.landmarks;
  const EmbeddedLandmarks& emb = sf.embedded;
  summary["slices_paired_inside_model_base"] = nlohmann::json::array();
  for (const PlaneCorrespondence& pc : lm.planes)
    if (pc.movedInsideBase)
      summary["slices_paired_inside_model_base"].push_back(
          {{"slice", pc.slice}, {"relative_position", pc.relativePosition}});
  if (lm.stackPlacement)
    summary["stack_placement"] = {{"base_depth_mm", lm.stackPlacement->baseDepth},
                                  {"length_mm", lm.stackPlacement->length},
                                  {"radius_rms_mm", lm.stackPlacement->radiusRms},
                                  {"contours", lm.stackPlacement->slices},
                                  {"fitted", lm.stackPlacement->epicardium ? "epi" : "endo"}};
  summary["landmarks_left_out"] = sf.leftOut;
  writeLandmarks(lm.pairs, stage.path("landmarks.csv"));
  writeLandmarkPointSets(lm.pairs, stage.path("landmarks_image.vtp"), stage.path("landmarks_model.vtp"));
  seconds["landmarks"] = contoursSeconds + sf.secondsLandmarks;
  summary["landmarks"] = lm.pairs.size();
  summary["apical_rings"] = sf.rings;
  const FoldFreeFit& checked = sf.checked;
  const SurfaceFit& fit = checked.fit;
  summary["landmark_weight"] = checked.attempts.back().weight;
  summary["folds"]["fitted"] = foldsJson(checked.attempts.back().folds);
  summary["folds"]["lsd"] = foldsJson(surfaceFolds(fit.lsd, &fit.aligned));
  for (const FitAttempt& a : checked.attempts)
    summary["folds"]["attempts"].push_back(
        {{"landmark_weight", a.weight}, {"landmarks_lowered_near_folds", a.lowered},
         {"lsd_rotation_iterations", a.rotationIterations},
         {"mean_residual_mm", a.meanResidual}, {"problem", a.problem()}});
  summary["sliver_relaxation"] = {{"vertices", fit.relaxedVertices}, {"max_move_mm", fit.relaxedMaxMove}};
  summary["robust"] = {{"rounds", r.fit.robustRounds}, {"huber_mm", r.fit.huberMm},
                       {"downweighted_landmarks", fit.downweightedLandmarks}};
  summary["base_limited_vertices"] = fit.baseLimitedVertices;
  summary["contour_points"] = fit.contourPoints;
  summary["landmark_slide_mm"] = fit.meanSlide;
  seconds["lso_pass1"] = prepared.seconds;
  seconds["global"] = fit.secondsGlobal;
  seconds["sliding"] = fit.secondsSliding;
  seconds["lsd"] = fit.secondsLsd;
  seconds["lso_pass2"] = fit.secondsPass2;
  writeTriangleMesh(fit.pass1, stage.path("pass1.vtp"));
  writeTriangleMesh(fit.aligned, stage.path("global.vtp"));
  writeTriangleMesh(fit.lsd, stage.path("lsd.vtp"));
  writeTriangleMesh(fit.fitted, stage.path("fitted.vtp"));
  const Eigen::VectorXd res = (surfacePointPositions(fit.landmarks, fit.fitted) - emb.image).rowwise().norm();
  summary["landmark_residual_mm"] = {{"mean", res.mean()}, {"max", res.maxCoeff()}};
  summary["quality"] = qualityJson(fit.fitted);
  summary["contour_distance_mm"] = contourDistanceJson(fit.fitted, sf.planeContours);

  // The baseline: thin-plate spline of the input model through the same landmarks.
  report(0.85, "thin-plate-spline baseline");
  t = std::chrono::steady_clock::now();
  const TriangleMesh tps = tpsBaseline(sf, model, input);
  seconds["tps"] = since(t);
  writeTriangleMesh(tps, stage.path("tps.vtp"));
  summary["tps"] = {{"quality", qualityJson(tps)}, {"contour_distance_mm", contourDistanceJson(tps, sf.planeContours)},
                    {"folds", foldsJson(surfaceFolds(tps, &input))}};

  if (r.crossValidate) {
    t = std::chrono::steady_clock::now();
    summary["cross_validation"] = crossValidate({slices, reference, given}, prepared, input, request,
                                                [&](double f) { report(0.85 + 0.03 * f, "cross-validation"); });
    seconds["cross_validation"] = since(t);
  }

  // The fitted surface's own LV frame: the FEM surfaces and the report's cameras use it.
  const LVFrame fittedFrame = modelLVFrame(fit.fitted.V, fit.fitted.F);

  // FEM export: tetrahedra of the fitted myocardium, its surfaces, the markers embedded.
  if (r.fem) {
    report(0.88, "tetrahedra");
    t = std::chrono::steady_clock::now();
    const TetMesh tets = tetrahedralize(fit.fitted, r.tets);
    const TetQuality tq = tetQuality(tets);
    const auto surfaces = lvSurfaces(tets, fittedFrame.axis, fittedFrame.base, fittedFrame.length);
    writeTetMeshVtu(tets, stage.path("myocardium.vtu"));
    writeFebio(tets, surfaces, stage.path("myocardium.feb"));
    nlohmann::json fem = {{"nodes", tets.V.rows()}, {"tetrahedra", tets.T.rows()},
                          {"min_dihedral_deg", tq.minDihedralDeg}, {"max_dihedral_deg", tq.maxDihedralDeg},
                          {"max_radius_edge_ratio", tq.maxRadiusEdgeRatio},
                          {"mean_radius_edge_ratio", tq.meanRadiusEdgeRatio}, {"inverted", tq.inverted},
                          {"volume_ml", tq.volume / 1000}};
    for (const auto& [name, F] : surfaces)
      fem["surface_facets"][name] = F.rows();
    if (!markers.empty())
      fem["markers"] = embedMarkers(markers, edFrame, tets, fit.fitted, stage);
    seconds["fem"] = since(t);
    summary["fem"] = fem;
  }

  if (!r.truth.empty()) {
    report(0.9, "scoring");
    const TriangleMesh truth = readTriangleMesh(r.truth);
    summary["distance_to_truth_mm"] = distanceJson(fit.fitted, truth);
    summary["tps"]["distance_to_truth_mm"] = distanceJson(tps, truth);
    if (r.fit.slide) {
      // TPS through the fit's slid pairs as well, so that the score shows what sliding alone gives.
      const std::vector<SurfacePoint> slid = embedOnSurface(surfacePointPositions(fit.landmarks, fit.pass1), input);
      const TriangleMesh tpsSlid = thinPlateSplineWarp(input, surfacePointPositions(slid, input), emb.image);
      summary["tps"]["with_slid_landmarks"] = {{"quality", qualityJson(tpsSlid)},
                                               {"distance_to_truth_mm", distanceJson(tpsSlid, truth)}};
    }
    summary["truth"] = std::filesystem::absolute(r.truth).string();
  }
  seconds["total"] = since(t0);
  summary["seconds"] = seconds;
  writeFileAtomically(stage.path("summary.json"), summary.dump(2) + "\n");

  // The report: views of the fit, quality histogram against TPS, slices.
  report(0.95, "report");
  ReportContent rc;
  rc.summary = summary;
  rc.slices = slicePictures;
  const QualitySeries series{{"fitted (LSO/LSD)", radiusRatios(fit.fitted)}, {"TPS baseline", radiusRatios(tps)}};
  writeQualityHistogramCsv(series, 20, stage.path("quality.csv"));
  writeQualityHistogramPng(series, 20, stage.path("quality.png"));
  rc.histogram.push_back({"radius ratio 2r/R of the fitted surface and of the TPS baseline", stage.path("quality.png")});
  if (canRender()) {
    std::filesystem::create_directories(stage.path("views"));
    for (const MeshView& v : renderMeshViews(fit.fitted, fittedFrame.axis, fittedFrame.reference, stage.path("views")))
      rc.views.push_back({"fitted surface, " + v.name + " view", v.png});
  } else
    rc.viewsNote = "No views of the fitted surface: no X display to render on (run under xvfb-run).";
  writeHtmlReport(rc, stage.path("report.html"));
  report(1.0, "done");
  return summary;
}

} // namespace tagmesh::app
