#pragma once
// The 4-filter framework of the method: global similarity -> LSO pass 1 -> LSD -> LSO pass 2.
// Pass 1 depends only on the model, so it runs first, in model space, and can be cached
// (LSO commutes with similarities): fitSurface(pass1, ...) with a cached pass-1 model.
#include "tagmesh/deformation/LaplacianSurfaceDeformation.h"
#include "tagmesh/deformation/LaplacianSurfaceOptimization.h"
#include "tagmesh/deformation/Similarity.h"
#include "tagmesh/deformation/SurfacePoints.h"

#include <vector>

namespace tagmesh {

struct SurfaceFitOptions {
  int pass1Stride = 70;          ///< pass-1 anchors: every 70th vertex (40 on the 2833-vertex model)
  LsoOptions pass1;              ///< target, weight, crease angle, projection
  LsdOptions lsd;                ///< weight, outer iterations
  LsoOptions pass2 = pass2Defaults(); ///< image landmarks as anchors, weight high so they stay put

  static LsoOptions pass2Defaults()
  {
    LsoOptions o;
    o.weight = 100.0;
    return o;
  }
};

struct SurfaceFit {
  TriangleMesh pass1;   ///< model after LSO pass 1 (model space)
  std::vector<SurfacePoint> landmarks; ///< the model landmarks embedded in the pass-1 mesh
  Similarity global;    ///< model -> image
  TriangleMesh aligned; ///< pass 1 under the global similarity
  TriangleMesh lsd;     ///< after LSD
  TriangleMesh fitted;  ///< after LSO pass 2
};

/// LSO pass 1 of a model (cacheable per model).
TriangleMesh surfaceFitPass1(const TriangleMesh& model, const SurfaceFitOptions& options = {});

/// The whole framework. `modelLandmarks` are points on the model (vertex or triangle +
/// barycentric), `imageLandmarks` their targets (m x 3, same order). Pass `pass1` to reuse
/// a cached pass-1 model (nullptr: computed here).
SurfaceFit fitSurface(const TriangleMesh& model, const std::vector<SurfacePoint>& modelLandmarks,
                      const Eigen::MatrixX3d& imageLandmarks, const SurfaceFitOptions& options = {},
                      const TriangleMesh* pass1 = nullptr);

} // namespace tagmesh
