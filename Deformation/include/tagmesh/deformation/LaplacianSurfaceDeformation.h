#pragma once
// LSD (Sorkine et al. 2004, Laplacian surface editing): move control points (vertices or
// points inside triangles) to targets while the surface keeps its Laplacian coordinates
// delta = L_u V up to a per-vertex rotation and isotropic scale T_i:
//   min_V'  sum_i |T_i delta_i - (L_u V')_i|^2 + sum_c w^2 |c(V') - t_c|^2.
// Two ways to get T_i:
//  - linearised (Sorkine): T_i = s I + [h]x fitted to vertex i's 1-ring, a linear function of
//    V', so the whole problem is one sparse 3n x 3n system, factored once;
//  - rotation iterations: solve with T_i = I (the n x n ConstrainedLaplacian system, shared
//    with LSO), estimate each T_i exactly from the result (polar decomposition of the 1-ring
//    covariance), rotate delta, solve again with the same factorisation.
// Outer iterations follow either start. Both give the same accuracy on the LV fit
// (docs/deformation.md); the iterations are much faster and scale to 1M vertices, so they are
// the default.
#include "tagmesh/deformation/ConstrainedLaplacian.h"
#include "tagmesh/deformation/SurfacePoints.h"
#include "tagmesh/deformation/TriangleMesh.h"

#include <vector>

namespace tagmesh {

struct LsdOptions {
  double weight = 100.0;   ///< control weight w
  int iterations = 1;      ///< outer rotation re-estimations
  bool linearized = false; ///< start from Sorkine's linearised 3n x 3n system
};

/// LSD with a factored system whose points are the controls (weight = system.weight()).
Eigen::MatrixX3d laplacianSurfaceDeformation(const TriangleMesh& mesh, const ConstrainedLaplacian& system,
                                             const Eigen::MatrixX3d& targets, const LsdOptions& options = {});

/// LSD with its own factorisation.
TriangleMesh laplacianSurfaceDeformation(const TriangleMesh& mesh, const std::vector<SurfacePoint>& controls,
                                         const Eigen::MatrixX3d& targets, const LsdOptions& options = {});

} // namespace tagmesh
