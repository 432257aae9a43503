#pragma once
// The least-squares system shared by LSO and LSD: for target Laplacian coordinates delta and
// points c (vertices or barycentric points) pulled to targets t with weight w (times a
// per-point scale s_k, 1 unless given: soft points beside hard ones),
//   min_V' |L_u V' - delta|^2 + w^2 |S (C V' - t)|^2
//     <=>  (L_u^T L_u + w^2 C^T S^2 C) V' = L_u^T delta + w^2 C^T S^2 t,
// factored once (sparse Cholesky), then solved for any delta and t, three coordinates at a time.
#include "tagmesh/deformation/MeshConnectivity.h"
#include "tagmesh/deformation/SparseCholesky.h"
#include "tagmesh/deformation/SurfacePoints.h"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace tagmesh {

class ConstrainedLaplacian {
public:
  /// `mesh` gives the triangles the points refer to (it must match `connectivity`).
  ConstrainedLaplacian(std::shared_ptr<const MeshConnectivity> connectivity, const TriangleMesh& mesh,
                       const std::vector<SurfacePoint>& points, double weight, const std::string& what,
                       const Eigen::VectorXd& scales = {});

  /// V' (n x 3) for delta (n x 3) and point targets (m x 3).
  Eigen::MatrixX3d solve(const Eigen::MatrixX3d& delta, const Eigen::MatrixX3d& targets) const;

  const MeshConnectivity& connectivity() const { return *connectivity_; }
  const std::vector<SurfacePoint>& points() const { return points_; }
  double weight() const { return std::sqrt(w2_); }
  /// Each point's weight relative to weight() (all 1 unless given).
  const Eigen::VectorXd& scales() const { return scales_; }

private:
  std::shared_ptr<const MeshConnectivity> connectivity_;
  std::vector<SurfacePoint> points_;
  Eigen::VectorXd scales_;
  Eigen::SparseMatrix<double> Ct_; ///< C^T S^2
  double w2_ = 1;
  std::string what_;
  SparseCholesky chol_;
};

} // namespace tagmesh
