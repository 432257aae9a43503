#include "tagmesh/deformation/SurfaceFit.h"

#include "tagmesh/deformation/SurfaceDistance.h"
#include "tagmesh/segmentation/Error.h"

namespace tagmesh {

TriangleMesh surfaceFitPass1(const TriangleMesh& model, const SurfaceFitOptions& o)
{
  const auto anchors = strideVertices(static_cast<int>(model.V.rows()), o.pass1Stride);
  return laplacianSurfaceOptimization(model, anchors, surfacePointPositions(anchors, model), o.pass1);
}

SurfaceFit fitSurface(const TriangleMesh& model, const std::vector<SurfacePoint>& modelLandmarks,
                      const Eigen::MatrixX3d& imageLandmarks, const SurfaceFitOptions& o, const TriangleMesh* pass1)
{
  if (static_cast<Eigen::Index>(modelLandmarks.size()) != imageLandmarks.rows())
    throw Error("surface fit: " + std::to_string(modelLandmarks.size()) + " model landmarks but " +
                std::to_string(imageLandmarks.rows()) + " image landmarks");
  SurfaceFit fit;
  fit.pass1 = pass1 ? *pass1 : surfaceFitPass1(model, o);
  if (fit.pass1.V.rows() != model.V.rows() || fit.pass1.F != model.F)
    throw Error("surface fit: the cached pass-1 mesh does not belong to this model");
  // Pass 1 slid vertices along the surface: the landmarks, points of the model's surface,
  // are embedded again in the pass-1 mesh at their closest points.
  const Eigen::MatrixX3d onModel = surfacePointPositions(modelLandmarks, model);
  fit.landmarks = embedOnSurface(onModel, fit.pass1);
  fit.global = estimateSimilarity(onModel, imageLandmarks);
  fit.aligned = fit.pass1;
  fit.aligned.V = fit.global.apply(fit.pass1.V);
  fit.lsd = laplacianSurfaceDeformation(fit.aligned, fit.landmarks, imageLandmarks, o.lsd);
  fit.fitted = laplacianSurfaceOptimization(fit.lsd, fit.landmarks, imageLandmarks, o.pass2);
  return fit;
}

} // namespace tagmesh
