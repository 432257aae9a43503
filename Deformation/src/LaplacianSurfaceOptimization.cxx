#include "tagmesh/deformation/LaplacianSurfaceOptimization.h"

#include "tagmesh/deformation/Laplacian.h"
#include "tagmesh/segmentation/Error.h"

#include <cmath>

namespace tagmesh {

const char* toString(LsoTarget target)
{
  switch (target) {
  case LsoTarget::Zero: return "zero";
  case LsoTarget::CotangentNormals: return "cotangent";
  case LsoTarget::NormalProjected: return "normal";
  }
  return "?";
}

Eigen::MatrixX3d lsoTargetDelta(const TriangleMesh& mesh, LsoTarget target)
{
  switch (target) {
  case LsoTarget::Zero: return Eigen::MatrixX3d::Zero(mesh.V.rows(), 3);
  case LsoTarget::CotangentNormals: return cotangentLaplacian(mesh) * mesh.V;
  case LsoTarget::NormalProjected: break;
  }
  const Eigen::MatrixX3d d = uniformLaplacian(mesh.F, mesh.V.rows()) * mesh.V;
  const Eigen::MatrixX3d n = vertexNormals(mesh);
  return n.array().colwise() * (d.array() * n.array()).rowwise().sum();
}

LsoSolver::LsoSolver(const TriangleMesh& mesh, const std::vector<SurfacePoint>& anchors, double weight)
{
  if (!(std::isfinite(weight) && weight > 0))
    throw Error("LSO: anchor weight must be positive, found " + std::to_string(weight));
  if (anchors.empty())
    throw Error("LSO: at least one anchor is needed (the system is singular without)");
  const Eigen::SparseMatrix<double> L = uniformLaplacian(mesh.F, mesh.V.rows());
  const Eigen::SparseMatrix<double> C = surfacePointMatrix(anchors, mesh);
  Lt_ = L.transpose();
  Ct_ = C.transpose();
  w2_ = weight * weight;
  const Eigen::SparseMatrix<double> A = Lt_ * L + w2_ * (Ct_ * C);
  chol_.factor(A, "LSO");
}

Eigen::MatrixX3d LsoSolver::solve(const Eigen::MatrixX3d& anchorTargets, const Eigen::MatrixX3d& delta) const
{
  if (anchorTargets.rows() != Ct_.cols())
    throw Error("LSO: " + std::to_string(Ct_.cols()) + " anchors but " + std::to_string(anchorTargets.rows()) +
                " anchor targets");
  if (delta.rows() != Lt_.rows())
    throw Error("LSO: delta has " + std::to_string(delta.rows()) + " rows, mesh has " + std::to_string(Lt_.rows()) +
                " vertices");
  if (!anchorTargets.allFinite())
    throw Error("LSO: anchor targets contain NaN or infinite coordinates");
  const Eigen::MatrixXd rhs = Lt_ * delta + w2_ * (Ct_ * anchorTargets);
  return chol_.solve(rhs);
}

TriangleMesh laplacianSurfaceOptimization(const TriangleMesh& mesh, const std::vector<SurfacePoint>& anchors,
                                          const Eigen::MatrixX3d& anchorTargets, double weight, LsoTarget target)
{
  const LsoSolver solver(mesh, anchors, weight);
  TriangleMesh out = mesh;
  out.V = solver.solve(anchorTargets, lsoTargetDelta(mesh, target));
  return out;
}

} // namespace tagmesh
