#include "tagmesh/deformation/FoldFreeFit.h"

#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"

namespace tagmesh {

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
  FoldFreeFit out;
  std::string tried;
  for (double scale : fo.weightScales) {
    SurfaceFitOptions o = options;
    o.lsd.weight = options.lsd.weight * scale;
    // Pass 2 reuses LSD's factorisation when their weights agree.
    if (options.pass2.weight == options.lsd.weight)
      o.pass2.weight = o.lsd.weight;
    SurfaceFit fit = fitSurface(model, modelLandmarks, imageLandmarks, o, base, contours);
    FitAttempt a;
    a.weight = o.lsd.weight;
    a.folds = surfaceFolds(fit.fitted, &fit.aligned, fo.floor);
    const Eigen::VectorXd r = (surfacePointPositions(fit.landmarks, fit.fitted) - imageLandmarks).rowwise().norm();
    const Eigen::VectorXd& w = options.landmarkWeights;
    a.meanResidual = w.size() == r.size() ? r.dot(w) / w.sum() : r.mean(); // as the landmarks weigh
    a.sound = a.folds.sound() && a.meanResidual <= fo.maxMeanResidualMm;
    out.attempts.push_back(a);
    if (a.sound) {
      out.fit = std::move(fit);
      return out;
    }
    tried += (tried.empty() ? "" : "; ") + std::string("weight ") + formatNumber(a.weight, 3) + ": " + a.problem();
  }
  throw Error("fit: no landmark weight tried gives a fold-free surface that meets the landmarks (" + tried +
              "); check the contours for slices that disagree");
}

} // namespace tagmesh
