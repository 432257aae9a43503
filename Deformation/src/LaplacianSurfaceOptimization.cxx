#include "tagmesh/deformation/LaplacianSurfaceOptimization.h"

#include "tagmesh/deformation/Laplacian.h"
#include "tagmesh/deformation/SurfaceDistance.h"
#include "tagmesh/segmentation/Error.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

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

std::vector<int> featureVertices(const TriangleMesh& m, double degrees)
{
  std::map<std::pair<int, int>, std::vector<int>> edges;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      edges[std::minmax(a, b)].push_back(static_cast<int>(f));
    }
  auto normal = [&m](int f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    return Eigen::Vector3d((b - a).cross(c - a).normalized());
  };
  const double cosLimit = std::cos(degrees * M_PI / 180.0);
  std::set<int> out;
  for (const auto& [e, faces] : edges)
    if (faces.size() != 2 || normal(faces[0]).dot(normal(faces[1])) < cosLimit) {
      out.insert(e.first);
      out.insert(e.second);
    }
  return {out.begin(), out.end()};
}

TriangleMesh laplacianSurfaceOptimization(const TriangleMesh& mesh, const std::vector<SurfacePoint>& anchors,
                                          const Eigen::MatrixX3d& anchorTargets, const LsoOptions& o)
{
  if (anchorTargets.rows() != static_cast<Eigen::Index>(anchors.size()))
    throw Error("LSO: " + std::to_string(anchors.size()) + " anchors but " + std::to_string(anchorTargets.rows()) +
                " anchor targets");
  // Crease vertices join the anchors, held where they are.
  std::vector<SurfacePoint> all = anchors;
  const std::vector<int> creases = o.featureAngle > 0 ? featureVertices(mesh, o.featureAngle) : std::vector<int>{};
  Eigen::MatrixX3d targets(anchors.size() + creases.size(), 3);
  targets.topRows(anchors.size()) = anchorTargets;
  for (std::size_t k = 0; k < creases.size(); ++k) {
    all.push_back(SurfacePoint::atVertex(creases[k]));
    targets.row(anchors.size() + k) = mesh.V.row(creases[k]);
  }
  const LsoSolver solver(mesh, all, o.weight);
  TriangleMesh out = mesh;
  out.V = solver.solve(targets, lsoTargetDelta(mesh, o.target));
  if (o.projectToInput) {
    // Free vertices only: those of anchor triangles stay with their constraints.
    std::vector<char> held(mesh.V.rows(), 0);
    for (const SurfacePoint& p : all) {
      if (p.triangle < 0)
        held[p.vertex] = 1;
      else
        for (int k = 0; k < 3; ++k)
          held[mesh.F(p.triangle, k)] = 1;
    }
    const Eigen::MatrixX3d projected = closestPointsOnSurface(out.V, mesh);
    for (Eigen::Index i = 0; i < out.V.rows(); ++i)
      if (!held[i])
        out.V.row(i) = projected.row(i);
  }
  return out;
}

} // namespace tagmesh
