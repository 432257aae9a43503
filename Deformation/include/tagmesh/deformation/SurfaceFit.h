#pragma once
// The 4-filter framework of the method: global similarity -> LSO pass 1 -> LSD -> LSO pass 2.
// LSO pass 1 depends only on the model, so it runs first, in model space (LSO commutes with
// similarities), and is prepared once per model: prepareSurfaceFit() then fitSurface() for
// every image.
#include "tagmesh/deformation/BasePlaneLimit.h"
#include "tagmesh/deformation/ContourAttraction.h"
#include "tagmesh/deformation/LandmarkSliding.h"
#include "tagmesh/deformation/LaplacianSurfaceDeformation.h"
#include "tagmesh/deformation/LaplacianSurfaceOptimization.h"
#include "tagmesh/deformation/MeshConnectivity.h"
#include "tagmesh/deformation/Similarity.h"
#include "tagmesh/deformation/SliverRelaxation.h"
#include "tagmesh/deformation/SurfacePoints.h"

#include <memory>
#include <optional>
#include <vector>

namespace tagmesh {

struct SurfaceFitOptions {
  int pass1Stride = 70;  ///< pass-1 anchors: every 70th vertex (40 on the 2833-vertex model)
  LsoOptions pass1;      ///< pass 1: creases anchored, vertices projected back onto the model
  /// Slide the landmarks along the aligned model before LSD (LandmarkSliding.h).
  bool slide = true;
  SlidingOptions sliding;
  LsdOptions lsd = lsdDefaults(); ///< landmark weight, rotation iterations
  /// After the global similarity the remaining rotations are small: LSD started from the
  /// landmarks' similarity needs no re-estimation here (same accuracy measured with 0, 1 and
  /// 2 iterations, docs/deformation.md), which saves two solves.
  static LsdOptions lsdDefaults()
  {
    LsdOptions o;
    o.iterations = 0;
    return o;
  }
  /// Image landmarks as anchors with LSD's weight, so that pass 2 reuses LSD's
  /// factorisation; the creases are kept by their targets instead of anchors
  /// (laplacianSurfaceOptimization() with a system). anchorFeatures = true anchors them,
  /// with a factorisation of its own: same accuracy, about 10 ms slower.
  LsoOptions pass2 = pass2Defaults();
  BaseLimitOptions baseLimit; ///< with a base plane: how LSD keeps the surface below it
  ContourAttractionOptions contours; ///< with contours: LSD pulls the surface's cuts onto them
  /// Rounds of robust reweighting after LSD (Huber): landmarks farther than huberMm from the
  /// surface weigh as one at that distance (0: every landmark its full weight).
  int robustRounds = 0;
  double huberMm = 1.0;
  /// Each landmark's relative weight in LSD and pass 2 (empty: all 1): it multiplies the
  /// landmark weight (lsd.weight) of that landmark's row. The robust rounds multiply it.
  Eigen::VectorXd landmarkWeights;
  /// After pass 2, slivers relaxed along the surface (SliverRelaxation.h); false keeps pass 2's mesh.
  bool relaxSlivers = true;
  SliverRelaxationOptions slivers;

  static LsoOptions pass2Defaults()
  {
    LsoOptions o;
    o.weight = LsdOptions{}.weight;
    o.anchorFeatures = false;
    return o;
  }
};

/// What a fit needs of the model alone (cache it per model).
struct PreparedModel {
  TriangleMesh model;
  TriangleMesh pass1; ///< after LSO pass 1 (model space)
  std::shared_ptr<const MeshConnectivity> connectivity;
  double seconds = 0;
};

PreparedModel prepareSurfaceFit(const TriangleMesh& model, const SurfaceFitOptions& options = {});

struct SurfaceFit {
  TriangleMesh pass1;   ///< model after LSO pass 1 (model space)
  std::vector<SurfacePoint> landmarks; ///< the model landmarks in the pass-1 mesh (slid, with options.slide)
  double meanSlide = 0; ///< mean distance the landmarks slid on the aligned model, mm
  Similarity global;    ///< model -> image
  TriangleMesh aligned; ///< pass 1 under the global similarity
  TriangleMesh lsd;     ///< after LSD
  TriangleMesh fitted;  ///< after LSO pass 2 (and the sliver relaxation)
  int relaxedVertices = 0;      ///< vertices the sliver relaxation moved
  int downweightedLandmarks = 0; ///< landmarks the robust rounds weighed less
  double relaxedMaxMove = 0;    ///< mm, the farthest one of them moved
  int baseLimitedVertices = 0; ///< vertices LSD held on the base plane
  int contourPoints = 0;        ///< cut points LSD pulled onto the contours in its last round
  /// Wall-clock seconds of each stage (pass1: preparation, 0 when it was prepared before).
  double secondsPass1 = 0, secondsGlobal = 0, secondsSliding = 0, secondsLsd = 0, secondsPass2 = 0;
};

/// The whole framework for one image. `modelLandmarks` are points on the model (vertex or
/// triangle + barycentric), `imageLandmarks` their targets (m x 3, same order). With `base`
/// (the image's base plane, normal pointing away from the apex) no vertex of the fit lies
/// beyond it (BasePlaneLimit.h). With `contours` (the image slices' contours the landmarks
/// were sampled from), LSD also pulls the surface's cuts by the slice planes onto them
/// (ContourAttraction.h).
SurfaceFit fitSurface(const PreparedModel& model, const std::vector<SurfacePoint>& modelLandmarks,
                      const Eigen::MatrixX3d& imageLandmarks, const SurfaceFitOptions& options = {},
                      const std::optional<Plane>& base = std::nullopt,
                      const std::vector<PlaneContours>& contours = {});
SurfaceFit fitSurface(const TriangleMesh& model, const std::vector<SurfacePoint>& modelLandmarks,
                      const Eigen::MatrixX3d& imageLandmarks, const SurfaceFitOptions& options = {},
                      const std::optional<Plane>& base = std::nullopt,
                      const std::vector<PlaneContours>& contours = {});

} // namespace tagmesh
