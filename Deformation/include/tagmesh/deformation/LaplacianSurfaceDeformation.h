#pragma once
// LSD (Sorkine et al. 2004, Laplacian surface editing): move control points (vertices or
// points inside triangles) to targets while the surface keeps its Laplacian coordinates
// delta = L_u V up to a per-vertex rotation and isotropic scale T_i:
//   min_V'  sum_i |T_i(V') delta_i - (L_u V')_i|^2 + sum_c w^2 |c(V') - t_c|^2,
// T_i = the linearised similarity (s I + [h]x) that best maps vertex i's 1-ring onto its new
// position, a linear function of V'. That is one sparse 3n x 3n system, factored once.
// Optional outer iterations then estimate each T_i exactly (polar decomposition of the 1-ring
// covariance), rotate delta and re-solve the n x n system (L_u^T L_u + w^2 C^T C), also
// factored once: they correct what the linearisation misses at larger angles.
#include "tagmesh/deformation/SparseCholesky.h"
#include "tagmesh/deformation/SurfacePoints.h"
#include "tagmesh/deformation/TriangleMesh.h"

#include <vector>

namespace tagmesh {

struct LsdOptions {
  double weight = 10.0;     ///< control weight w
  int iterations = 2;       ///< outer rotation re-estimations after the linearised solve
  bool linearized = true;   ///< false: skip the 3n system, start from delta as is (large meshes)
};

class LsdSolver {
public:
  LsdSolver(const TriangleMesh& mesh, const std::vector<SurfacePoint>& controls, const LsdOptions& options = {});
  /// The deformed vertices for control targets (m x 3).
  Eigen::MatrixX3d solve(const Eigen::MatrixX3d& targets) const;

private:
  Eigen::MatrixX3d rotatedDelta(const Eigen::MatrixX3d& current) const;
  TriangleMesh mesh_;
  LsdOptions options_;
  std::vector<std::vector<int>> rings_;
  Eigen::MatrixX3d delta_;
  Eigen::SparseMatrix<double> Lt_, Ct_, C3t_;
  SparseCholesky linear_;  // 3n x 3n linearised system
  SparseCholesky poisson_; // n x n system of the outer iterations
};

TriangleMesh laplacianSurfaceDeformation(const TriangleMesh& mesh, const std::vector<SurfacePoint>& controls,
                                         const Eigen::MatrixX3d& targets, const LsdOptions& options = {});

} // namespace tagmesh
