#pragma once
// Volumetric Laplacian deformation of a tetrahedral mesh: given vertices (handles moved to
// targets, fixed vertices kept) are constrained, the others follow by keeping their
// Laplacian coordinates, with the single Laplacian (Ls p' = Ls p: harmonic displacement) or
// the bi-Laplacian (L^T M^-1 L, L the cotangent Laplacian corrected at the boundary:
// biharmonic displacement, smooth across the handles). The system is factored once per constraint set; solve() reuses it for any
// targets (interactive drags).
#include "tagmesh/deformation/SparseCholesky.h"
#include "tagmesh/deformation/TetLaplacian.h"

#include <vector>

namespace tagmesh {

enum class LaplacianOrder { Single, Bi };

class VolumeLaplacianDeformation {
public:
  /// `constrained`: vertex ids (handles and fixed ones), at least one, no repeats. Throws
  /// Error for ids out of range, a degenerate tetrahedron, or a system without a unique
  /// solution (a part of the mesh with no constrained vertex).
  VolumeLaplacianDeformation(const TetMesh& mesh, std::vector<int> constrained, LaplacianOrder order,
                             DualCell cell = DualCell::Voronoi);

  /// All vertex positions with the constrained vertices at `targets` (one row per entry of
  /// `constrained`, same order).
  Eigen::MatrixX3d solve(const Eigen::MatrixX3d& targets) const;

  const std::vector<int>& constrained() const { return constrained_; }

private:
  Eigen::MatrixX3d rest_;
  std::vector<int> constrained_, free_;
  Eigen::SparseMatrix<double> Kfc_; ///< free x constrained block of the system
  SparseCholesky factor_;           ///< of -K_ff (positive definite)
};

} // namespace tagmesh
