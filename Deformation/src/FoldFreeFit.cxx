#include "tagmesh/deformation/FoldFreeFit.h"

#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"

#include <algorithm>

namespace tagmesh {
namespace {

// The landmarks within fo.localRings rings of the unsound triangles' vertices weighed
// fo.localScale times less; false when none is near.
bool lowerNearUnsound(const MeshConnectivity& c, const std::vector<int>& unsound,
                      const std::vector<SurfacePoint>& landmarks, const FoldFreeOptions& fo, Eigen::VectorXd& weights,
                      std::vector<char>& lowered)
{
  std::vector<char> near(static_cast<std::size_t>(c.vertexCount), 0);
  for (int f : unsound)
    for (int j = 0; j < 3; ++j)
      near[static_cast<std::size_t>(c.F(f, j))] = 1;
  for (int ring = 0; ring < fo.localRings; ++ring) {
    std::vector<char> grown = near;
    for (std::size_t v = 0; v < near.size(); ++v)
      if (near[v])
        for (int k = c.ringStart[v]; k < c.ringStart[v + 1]; ++k)
          grown[static_cast<std::size_t>(c.ring[k])] = 1;
    near = std::move(grown);
  }
  bool any = false;
  for (std::size_t i = 0; i < landmarks.size(); ++i) {
    const SurfacePoint& p = landmarks[i];
    bool hit = p.triangle < 0 ? near[static_cast<std::size_t>(p.vertex)] != 0 : false;
    for (int j = 0; p.triangle >= 0 && j < 3; ++j)
      hit = hit || near[static_cast<std::size_t>(c.F(p.triangle, j))];
    if (hit) {
      weights[static_cast<Eigen::Index>(i)] *= fo.localScale;
      lowered[i] = 1;
      any = true;
    }
  }
  return any;
}

} // namespace

std::string FitAttempt::problem() const
{
  std::string p = folds.problem();
  if (!sound && p.empty())
    p = "landmarks missed by " + formatNumber(meanResidual, 2) + " mm on average";
  return p;
}

FoldFreeFit fitSurfaceFoldFree(const PreparedModel& model, const std::vector<SurfacePoint>& modelLandmarks,
                               const Eigen::MatrixX3d& imageLandmarks, const SurfaceFitOptions& options,
                               const std::optional<Plane>& base, const std::vector<PlaneContours>& contours,
                               const FoldFreeOptions& fo)
{
  if (fo.weightScales.empty())
    throw Error("fit: no landmark weight to try");
  const Eigen::Index m = imageLandmarks.rows();
  // (fitSurface refuses weights of the wrong count)
  const Eigen::VectorXd given = options.landmarkWeights.size() ? options.landmarkWeights : Eigen::VectorXd::Ones(m);
  FoldFreeFit out;
  std::string tried;
  int rotations = options.lsd.iterations; // once raised, kept for the softer weights too
  for (double scale : fo.weightScales) {
    SurfaceFitOptions o = options;
    o.lsd.weight = options.lsd.weight * scale;
    // Pass 2 reuses LSD's factorisation when their weights agree.
    if (options.pass2.weight == options.lsd.weight)
      o.pass2.weight = o.lsd.weight;
    o.landmarkWeights = given;
    std::vector<char> lowered(static_cast<std::size_t>(m), 0);
    int round = 0;
    for (;;) {
      o.lsd.iterations = rotations;
      SurfaceFit fit = fitSurface(model, modelLandmarks, imageLandmarks, o, base, contours);
      FitAttempt a;
      a.weight = o.lsd.weight;
      a.rotationIterations = rotations;
      a.lowered = static_cast<int>(std::count(lowered.begin(), lowered.end(), 1));
      a.folds = surfaceFolds(fit.fitted, &fit.aligned, fo.floor);
      const Eigen::VectorXd r = (surfacePointPositions(fit.landmarks, fit.fitted) - imageLandmarks).rowwise().norm();
      a.meanResidual = r.dot(o.landmarkWeights) / o.landmarkWeights.sum(); // as the landmarks weigh
      a.sound = a.folds.sound() && a.meanResidual <= fo.maxMeanResidualMm;
      out.attempts.push_back(a);
      if (a.sound) {
        out.fit = std::move(fit);
        return out;
      }
      std::string how; // what this attempt changed, in one parenthesis
      if (a.lowered)
        how = std::to_string(a.lowered) + " near folds lower";
      if (rotations > options.lsd.iterations)
        how += (how.empty() ? "" : ", ") + std::string("rotations re-estimated ") + std::to_string(rotations) + "x";
      tried += (tried.empty() ? "" : "; ") + std::string("weight ") + formatNumber(a.weight, 3) +
               (how.empty() ? "" : " (" + how + ")") + ": " + a.problem();
      // Missing the data is not mended by weighing it less; folds are, near them.
      if (a.folds.sound())
        break;
      // A model far from the subject's shape is sheared by one estimate of LSD's rotations:
      // re-estimate them before any data is weighed less.
      if (rotations < fo.rotationIterations) {
        rotations = fo.rotationIterations;
        continue;
      }
      if (round++ == fo.localRounds ||
          !lowerNearUnsound(*model.connectivity, a.folds.unsound, fit.landmarks, fo, o.landmarkWeights, lowered))
        break;
    }
  }
  throw Error("fit: no landmark weight tried gives a fold-free surface that meets the landmarks (" + tried +
              "); check the contours for slices that disagree");
}

} // namespace tagmesh
