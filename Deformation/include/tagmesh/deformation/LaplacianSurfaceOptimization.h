#pragma once
// LSO (Nealen et al. 2006): minimise |L_u V' - delta|^2 + sum_a w^2 |c_a(V') - t_a|^2, per
// coordinate, through the normal equations (L_u^T L_u + w^2 C^T C) V' = L_u^T delta + w^2 C^T t,
// factored once for all three coordinates and for any number of target sets.
//   delta = 0:                  membrane smoothing (shrinks between sparse anchors);
//   delta = L_c V (cotangent):  triangle shape optimisation (Nealen): the uniform Laplacian
//                               regularises triangles while the cotangent normals keep the shape;
//   delta = (n.L_u V) n:        the uniform Laplacian of the input without its tangential part
//                               (n: area-weighted vertex normal): same idea, and the normal
//                               offsets keep the uniform Laplacian's own scale.
#include "tagmesh/deformation/SparseCholesky.h"
#include "tagmesh/deformation/SurfacePoints.h"
#include "tagmesh/deformation/TriangleMesh.h"

#include <vector>

namespace tagmesh {

enum class LsoTarget {
  Zero,            ///< delta = 0
  CotangentNormals, ///< delta = cotangent Laplacian of the input geometry (default)
  NormalProjected   ///< delta = normal part of the uniform Laplacian of the input
};

const char* toString(LsoTarget target);

/// The right-hand side delta (n x 3) of LSO for `mesh`.
Eigen::MatrixX3d lsoTargetDelta(const TriangleMesh& mesh, LsoTarget target);

class LsoSolver {
public:
  /// Factors the system of `mesh`'s connectivity with `anchors` of weight `weight` (> 0).
  LsoSolver(const TriangleMesh& mesh, const std::vector<SurfacePoint>& anchors, double weight);
  /// V' for anchor targets (m x 3) and delta (n x 3).
  Eigen::MatrixX3d solve(const Eigen::MatrixX3d& anchorTargets, const Eigen::MatrixX3d& delta) const;

private:
  Eigen::SparseMatrix<double> Lt_;  // L_u^T
  Eigen::SparseMatrix<double> Ct_;  // C^T
  double w2_;
  SparseCholesky chol_;
};

/// Options of one LSO pass.
struct LsoOptions {
  LsoTarget target = LsoTarget::CotangentNormals; ///< chosen by measurement: docs/deformation.md
  double weight = 1.0;          ///< anchor weight
  double featureAngle = 35.0;   ///< vertices on edges whose dihedral angle exceeds this (degrees)
                                ///< are anchored where they are, so creases (the base rim) stay;
                                ///< 0 turns it off
  bool projectToInput = true;   ///< move the free vertices back onto the input surface afterwards
                                ///< (tangential relaxation: quality changes, shape does not)
};

/// Vertices on edges with a dihedral angle above `degrees`.
std::vector<int> featureVertices(const TriangleMesh& mesh, double degrees);

/// One LSO pass: anchors held (softly) at `anchorTargets`, delta from the input geometry.
TriangleMesh laplacianSurfaceOptimization(const TriangleMesh& mesh, const std::vector<SurfacePoint>& anchors,
                                          const Eigen::MatrixX3d& anchorTargets, const LsoOptions& options = {});

} // namespace tagmesh
