#pragma once
// LSO (Nealen et al. 2006, Laplacian mesh optimisation): minimise
//   |L_u V' - delta|^2 + sum_a w^2 |c_a(V') - t_a|^2
// (ConstrainedLaplacian.h), with
//   delta = 0:                  membrane smoothing (shrinks between sparse anchors);
//   delta = L_c V (cotangent):  triangle shape optimisation: the uniform Laplacian regularises
//                               triangles while the cotangent normals keep the shape (default);
//   delta = (n.L_u V) n:        the uniform Laplacian of the input without its tangential part.
// Creases (edges with a dihedral angle above featureAngle, e.g. the base rim) are kept, by
// anchoring their vertices or, with a shared system, by asking no change of them, and the
// other vertices may be projected back onto the input surface: the pass then changes
// triangle shapes, not the surface.
#include "tagmesh/deformation/ConstrainedLaplacian.h"
#include "tagmesh/deformation/SurfacePoints.h"
#include "tagmesh/deformation/TriangleMesh.h"

#include <memory>
#include <vector>

namespace tagmesh {

enum class LsoTarget {
  Zero,             ///< delta = 0
  CotangentNormals, ///< delta = cotangent Laplacian of the input geometry (default)
  NormalProjected   ///< delta = normal part of the uniform Laplacian of the input
};

const char* toString(LsoTarget target);

/// The right-hand side delta (n x 3) of LSO for `mesh`.
Eigen::MatrixX3d lsoTargetDelta(const TriangleMesh& mesh, const MeshConnectivity& connectivity, LsoTarget target);

struct LsoOptions {
  LsoTarget target = LsoTarget::CotangentNormals; ///< chosen by measurement: docs/deformation.md
  double weight = 1.0;          ///< anchor weight
  double featureAngle = 35.0;   ///< creases: edges with a dihedral angle above this (degrees); 0 = none
  bool anchorFeatures = true;   ///< true: crease vertices are anchors; false: they and their
                                ///< one-rings are put back where they were
  bool projectToInput = true;   ///< move the other free vertices back onto the input surface
};

/// Vertices on crease edges (dihedral angle above `degrees`) or boundary edges.
std::vector<int> featureVertices(const TriangleMesh& mesh, const MeshConnectivity& connectivity, double degrees);

/// One LSO pass with its own factorisation (anchors and, with anchorFeatures, the creases).
TriangleMesh laplacianSurfaceOptimization(const TriangleMesh& mesh, const std::vector<SurfacePoint>& anchors,
                                          const Eigen::MatrixX3d& anchorTargets, const LsoOptions& options = {});
/// The same with the connectivity of `mesh`'s triangles given (computed once per model).
TriangleMesh laplacianSurfaceOptimization(const TriangleMesh& mesh, std::shared_ptr<const MeshConnectivity> connectivity,
                                          const std::vector<SurfacePoint>& anchors, const Eigen::MatrixX3d& anchorTargets,
                                          const LsoOptions& options = {});

/// One LSO pass reusing a factored system of `mesh`'s triangles (its points are the anchors).
/// options.anchorFeatures is ignored: on the creases and their one-rings the target is the
/// mesh's own uniform Laplacian (no change asked) and those vertices are put back exactly.
/// Used by the fit, whose LSD and LSO pass 2 share one factorisation.
TriangleMesh laplacianSurfaceOptimization(const TriangleMesh& mesh, const ConstrainedLaplacian& system,
                                          const Eigen::MatrixX3d& anchorTargets, const LsoOptions& options = {});

} // namespace tagmesh
