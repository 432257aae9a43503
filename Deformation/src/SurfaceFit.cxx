#include "tagmesh/deformation/SurfaceFit.h"

#include "tagmesh/deformation/SurfaceDistance.h"
#include "tagmesh/segmentation/Error.h"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace tagmesh {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Row scales of the landmarks' weights: a weight multiplies the landmark weight, as
// --landmark-weight does (the robust rounds' Huber factors multiply it in turn).
Eigen::VectorXd landmarkRowScales(const Eigen::VectorXd& w, Eigen::Index count)
{
  if (w.size() == 0)
    return Eigen::VectorXd::Ones(count);
  if (w.size() != count)
    throw Error("surface fit: " + std::to_string(w.size()) + " landmark weights for " + std::to_string(count) +
                " landmarks");
  if (!w.allFinite() || (w.array() <= 0).any())
    throw Error("surface fit: landmark weights must be positive and finite");
  return w;
}

/// The points `onModel` (on the model's surface, near the triangles of `original`) embedded
/// in `moved`, a tangentially relaxed copy of the model: the closest point among the
/// triangles around the original triangle's vertices (pass 1 moves vertices by a fraction of
/// an edge).
std::vector<SurfacePoint> reembed(const std::vector<SurfacePoint>& original, const Eigen::MatrixX3d& onModel,
                                  const TriangleMesh& moved, const MeshConnectivity& c)
{
  std::vector<SurfacePoint> out;
  std::vector<int> verts;
  for (std::size_t k = 0; k < original.size(); ++k) {
    const SurfacePoint& p = original[k];
    verts.clear();
    if (p.triangle < 0)
      verts.push_back(p.vertex);
    else
      for (int j = 0; j < 3; ++j)
        verts.push_back(moved.F(p.triangle, j));
    const Eigen::Vector3d q = onModel.row(k);
    double best = 1e300;
    SurfacePoint sp = p;
    for (int v : verts)
      for (int r = c.faceStart[v]; r < c.faceStart[v + 1]; ++r) {
        const int f = c.vertexFaces[r];
        const Eigen::Vector3d a = moved.V.row(moved.F(f, 0)), b = moved.V.row(moved.F(f, 1)),
                              cc = moved.V.row(moved.F(f, 2));
        const Eigen::Vector3d x = closestPointOnTriangle(q, a, b, cc);
        const double d = (x - q).squaredNorm();
        if (d < best) {
          best = d;
          sp = surfacePointIn(moved, f, x);
        }
      }
    out.push_back(sp);
  }
  return out;
}

} // namespace

PreparedModel prepareSurfaceFit(const TriangleMesh& model, const SurfaceFitOptions& o)
{
  const auto t = Clock::now();
  PreparedModel p;
  p.model = model;
  p.connectivity = MeshConnectivity::build(model.F, model.V.rows());
  const auto anchors = strideVertices(static_cast<int>(model.V.rows()), o.pass1Stride);
  p.pass1 = laplacianSurfaceOptimization(model, p.connectivity, anchors, surfacePointPositions(anchors, model), o.pass1);
  p.seconds = since(t);
  return p;
}

SurfaceFit fitSurface(const PreparedModel& pm, const std::vector<SurfacePoint>& modelLandmarks,
                      const Eigen::MatrixX3d& imageLandmarks, const SurfaceFitOptions& o,
                      const std::optional<Plane>& base, const std::vector<PlaneContours>& contours)
{
  if (!(o.contours.rounds >= 0 && std::isfinite(o.contours.scale) && o.contours.scale > 0))
    throw Error("surface fit: contour rounds must not be negative, their weight must be positive");
  if (static_cast<Eigen::Index>(modelLandmarks.size()) != imageLandmarks.rows())
    throw Error("surface fit: " + std::to_string(modelLandmarks.size()) + " model landmarks but " +
                std::to_string(imageLandmarks.rows()) + " image landmarks");
  SurfaceFit fit;
  auto t = Clock::now();
  fit.pass1 = pm.pass1;
  // Pass 1 slid vertices along the surface: the landmarks, points of the model's surface,
  // are embedded again in the pass-1 mesh.
  const Eigen::MatrixX3d onModel = surfacePointPositions(modelLandmarks, pm.model);
  fit.landmarks = reembed(modelLandmarks, onModel, pm.pass1, *pm.connectivity);
  fit.global = estimateSimilarity(onModel, imageLandmarks);
  fit.aligned = fit.pass1;
  fit.aligned.V = fit.global.apply(fit.pass1.V);
  fit.secondsGlobal = since(t);
  if (o.slide) {
    t = Clock::now();
    const Eigen::MatrixX3d before = surfacePointPositions(fit.landmarks, fit.aligned);
    fit.landmarks = slideLandmarks(fit.aligned, pm.connectivity, fit.landmarks, imageLandmarks, o.sliding);
    fit.meanSlide = (surfacePointPositions(fit.landmarks, fit.aligned) - before).rowwise().norm().mean();
    fit.secondsSliding = since(t);
  }
  t = Clock::now();
  std::shared_ptr<const ConstrainedLaplacian> system;
  std::vector<SurfacePoint> controls;
  Eigen::MatrixX3d targets;
  fit.lsd = fit.aligned;
  const Eigen::VectorXd priorScales = landmarkRowScales(o.landmarkWeights, imageLandmarks.rows());
  Eigen::VectorXd landmarkScales = priorScales; // robust rounds lower some
  // LSD through the landmarks and the soft points `extra` (with the base limit when given).
  const auto deform = [&](const std::vector<SurfacePoint>& extra, const Eigen::MatrixX3d& extraTargets, double scale) {
    std::vector<SurfacePoint> points = fit.landmarks;
    points.insert(points.end(), extra.begin(), extra.end());
    Eigen::MatrixX3d to(imageLandmarks.rows() + extraTargets.rows(), 3);
    to << imageLandmarks, extraTargets;
    Eigen::VectorXd scales(to.rows());
    scales << landmarkScales, Eigen::VectorXd::Constant(extraTargets.rows(), scale);
    if (base) {
      LimitedDeformation d =
          laplacianDeformationBelowPlane(fit.aligned, pm.connectivity, points, to, *base, o.lsd, o.baseLimit, scales);
      fit.lsd.V = std::move(d.V);
      system = d.system;
      controls = std::move(d.controls);
      targets = std::move(d.targets);
      fit.baseLimitedVertices = d.limitedVertices;
    } else {
      system = std::make_shared<const ConstrainedLaplacian>(pm.connectivity, fit.aligned, points, o.lsd.weight, "LSD",
                                                            scales);
      fit.lsd.V = laplacianSurfaceDeformation(fit.aligned, *system, to, o.lsd);
      controls = std::move(points);
      targets = std::move(to);
    }
  };
  deform({}, Eigen::MatrixX3d(0, 3), 1.0);
  ContourPairs attracted;
  for (int round = 0; round < o.contours.rounds && !contours.empty(); ++round) {
    ContourPairs cp = contourPairs(fit.lsd, contours, o.contours);
    if (cp.points.empty())
      break;
    deform(cp.points, cp.targets, o.contours.scale);
    fit.contourPoints = static_cast<int>(cp.points.size());
    attracted = std::move(cp);
  }
  // Robust rounds (Huber, by reweighting): a landmark farther from the surface than huberMm
  // pulls with the weight of one at that distance, so that a few bad points cannot pull spikes.
  for (int round = 0; round < o.robustRounds; ++round) {
    const Eigen::VectorXd r = (surfacePointPositions(fit.landmarks, fit.lsd) - imageLandmarks).rowwise().norm();
    for (Eigen::Index i = 0; i < r.size(); ++i)
      landmarkScales[i] = priorScales[i] * (r[i] > o.huberMm ? std::sqrt(o.huberMm / r[i]) : 1.0);
    deform(attracted.points, attracted.targets, o.contours.scale);
  }
  fit.downweightedLandmarks = static_cast<int>((landmarkScales.array() < priorScales.array()).count());
  fit.secondsLsd = since(t);
  t = Clock::now();
  // Pass 2 keeps the limited vertices where LSD held them, as it keeps the landmarks.
  if (o.pass2.weight == o.lsd.weight && !o.pass2.anchorFeatures)
    fit.fitted = laplacianSurfaceOptimization(fit.lsd, *system, targets, o.pass2);
  else {
    // A factorisation of its own holds every control with one weight: the hard ones only,
    // without the contour points (after the landmarks, before the held base vertices).
    const std::size_t softBegin = fit.landmarks.size(), softEnd = softBegin + fit.contourPoints;
    std::vector<SurfacePoint> hard;
    std::vector<Eigen::Index> rows;
    for (std::size_t k = 0; k < controls.size(); ++k)
      if (k < softBegin || k >= softEnd) {
        hard.push_back(controls[k]);
        rows.push_back(static_cast<Eigen::Index>(k));
      }
    fit.fitted = laplacianSurfaceOptimization(fit.lsd, pm.connectivity, hard, targets(rows, Eigen::all), o.pass2);
  }
  if (o.relaxSlivers) {
    std::vector<int> carriers; // the landmarks' vertices stay: the landmarks are met as before
    for (const SurfacePoint& p : fit.landmarks)
      if (p.triangle < 0)
        carriers.push_back(p.vertex);
      else
        for (int j = 0; j < 3; ++j)
          carriers.push_back(fit.fitted.F(p.triangle, j));
    const SliverRelaxation r = relaxSlivers(fit.fitted, *pm.connectivity, base, o.slivers, carriers);
    fit.fitted.V = r.V;
    fit.relaxedVertices = r.movedVertices;
    fit.relaxedMaxMove = r.maxMove;
  }
  fit.secondsPass2 = since(t);
  return fit;
}

SurfaceFit fitSurface(const TriangleMesh& model, const std::vector<SurfacePoint>& modelLandmarks,
                      const Eigen::MatrixX3d& imageLandmarks, const SurfaceFitOptions& o,
                      const std::optional<Plane>& base, const std::vector<PlaneContours>& contours)
{
  const PreparedModel pm = prepareSurfaceFit(model, o);
  SurfaceFit fit = fitSurface(pm, modelLandmarks, imageLandmarks, o, base, contours);
  fit.secondsPass1 = pm.seconds;
  return fit;
}

} // namespace tagmesh
