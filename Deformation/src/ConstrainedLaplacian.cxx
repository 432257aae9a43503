#include "tagmesh/deformation/ConstrainedLaplacian.h"

#include "tagmesh/segmentation/Error.h"

#include <cmath>

namespace tagmesh {

ConstrainedLaplacian::ConstrainedLaplacian(std::shared_ptr<const MeshConnectivity> connectivity, const TriangleMesh& mesh,
                                           const std::vector<SurfacePoint>& points, double weight,
                                           const std::string& what, const Eigen::VectorXd& scales)
    : connectivity_(std::move(connectivity)), points_(points), what_(what)
{
  if (!(std::isfinite(weight) && weight > 0))
    throw Error(what + ": weight must be positive, found " + std::to_string(weight));
  if (points.empty())
    throw Error(what + ": at least one constrained point is needed (the system is singular without)");
  if (connectivity_->vertexCount != mesh.V.rows() || connectivity_->F.rows() != mesh.F.rows())
    throw Error(what + ": mesh and connectivity do not match");
  const Eigen::Index m = static_cast<Eigen::Index>(points.size());
  if (scales.size() != 0 && scales.size() != m)
    throw Error(what + ": " + std::to_string(scales.size()) + " point scales for " + std::to_string(m) + " points");
  if (scales.size() != 0 && !(scales.allFinite() && scales.minCoeff() > 0))
    throw Error(what + ": point scales must be positive and finite");
  scales_ = scales.size() != 0 ? scales : Eigen::VectorXd::Ones(m);
  const Eigen::SparseMatrix<double> SC = scales_.asDiagonal() * surfacePointMatrix(points, mesh);
  Ct_ = (scales_.asDiagonal() * SC).transpose();
  w2_ = weight * weight;
  chol_.factor(connectivity_->constrainedNormalMatrix(SC, w2_), what, &connectivity_->ordering);
}

Eigen::MatrixX3d ConstrainedLaplacian::solve(const Eigen::MatrixX3d& delta, const Eigen::MatrixX3d& targets) const
{
  if (targets.rows() != Ct_.cols())
    throw Error(what_ + ": " + std::to_string(Ct_.cols()) + " constrained points but " +
                std::to_string(targets.rows()) + " targets");
  if (delta.rows() != connectivity_->vertexCount)
    throw Error(what_ + ": delta has " + std::to_string(delta.rows()) + " rows, mesh has " +
                std::to_string(connectivity_->vertexCount) + " vertices");
  if (!targets.allFinite())
    throw Error(what_ + ": targets contain NaN or infinite coordinates");
  return chol_.solve(connectivity_->Lt * delta + w2_ * (Ct_ * targets));
}

} // namespace tagmesh
