#include "tagmesh/deformation/VolumeLaplacianDeformation.h"

#include "tagmesh/deformation/ConstrainedBlocks.h"

#include "tagmesh/segmentation/Error.h"

#include <algorithm>

namespace tagmesh {

VolumeLaplacianDeformation::VolumeLaplacianDeformation(const TetMesh& mesh, std::vector<int> constrained,
                                                       LaplacianOrder order, DualCell cell)
    : rest_(mesh.V), constrained_(std::move(constrained))
{
  const Eigen::Index n = mesh.V.rows();
  if (constrained_.empty())
    throw Error("volume deformation: no constrained vertex (give handles or fixed vertices)");
  std::vector<int> role(n, -1); // index among the constrained, or -1
  for (std::size_t k = 0; k < constrained_.size(); ++k) {
    const int v = constrained_[k];
    if (v < 0 || v >= n)
      throw Error("volume deformation: vertex id " + std::to_string(v) + " out of range (mesh has " +
                  std::to_string(n) + " vertices)");
    if (role[v] >= 0)
      throw Error("volume deformation: vertex " + std::to_string(v) + " is constrained twice");
    role[v] = static_cast<int>(k);
  }
  const Eigen::SparseMatrix<double> Ls = tetCotangentLaplacian(mesh);
  Eigen::SparseMatrix<double> K;
  if (order == LaplacianOrder::Single)
    K = Ls;
  else {
    // L^T M^-1 L with L = Ls + N, the Laplacian corrected at the boundary vertices so that it
    // vanishes on linear fields everywhere: affine maps are reproduced exactly, and every
    // row counts (a thin slab has few interior vertices).
    const Eigen::VectorXd M = tetMassDiagonal(mesh, cell);
    const Eigen::SparseMatrix<double> L = Ls + tetBoundaryFlux(mesh);
    K = -(Eigen::SparseMatrix<double>(L.transpose()) * M.cwiseInverse().asDiagonal() * L);
  }
  ConstrainedBlocks blocks = constrainedBlocks(K, constrained_);
  free_ = std::move(blocks.free);
  Kfc_ = std::move(blocks.fc);
  const Eigen::SparseMatrix<double> A = -blocks.ff; // positive definite
  if (!free_.empty())
    factor_.factor(A, order == LaplacianOrder::Single ? "volume Laplacian" : "volume bi-Laplacian");
}

Eigen::MatrixX3d VolumeLaplacianDeformation::solve(const Eigen::MatrixX3d& targets) const
{
  if (targets.rows() != static_cast<Eigen::Index>(constrained_.size()) || !targets.allFinite())
    throw Error("volume deformation: " + std::to_string(targets.rows()) + " targets for " +
                std::to_string(constrained_.size()) + " constrained vertices, or non-finite targets");
  // Displacements d: K_ff d_f = -K_fc d_c, i.e. (-K_ff) d_f = K_fc d_c.
  Eigen::MatrixX3d dc(targets.rows(), 3);
  for (std::size_t k = 0; k < constrained_.size(); ++k)
    dc.row(static_cast<Eigen::Index>(k)) = targets.row(static_cast<Eigen::Index>(k)) - rest_.row(constrained_[k]);
  Eigen::MatrixX3d out = rest_;
  for (std::size_t k = 0; k < constrained_.size(); ++k)
    out.row(constrained_[k]) = targets.row(static_cast<Eigen::Index>(k));
  if (free_.empty())
    return out;
  const Eigen::MatrixXd rhs = Kfc_ * dc;
  const Eigen::MatrixXd df = factor_.solve(rhs);
  for (std::size_t k = 0; k < free_.size(); ++k)
    out.row(free_[k]) += df.row(static_cast<Eigen::Index>(k));
  return out;
}

} // namespace tagmesh
