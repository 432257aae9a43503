#include "tagmesh/deformation/LaplacianSurfaceDeformation.h"

#include "tagmesh/deformation/Laplacian.h"
#include "tagmesh/segmentation/Error.h"

#include <Eigen/Dense>

#include <cmath>

namespace tagmesh {
namespace {

/// 3 x 4 matrix D(d) with D(d) (s, h1, h2, h3) = s d + h x d.
Eigen::Matrix<double, 3, 4> similarityOf(const Eigen::Vector3d& d)
{
  Eigen::Matrix<double, 3, 4> D;
  D << d.x(), 0, d.z(), -d.y(), //
      d.y(), -d.z(), 0, d.x(),   //
      d.z(), d.y(), -d.x(), 0;
  return D;
}

} // namespace

LsdSolver::LsdSolver(const TriangleMesh& mesh, const std::vector<SurfacePoint>& controls, const LsdOptions& o)
    : mesh_(mesh), options_(o)
{
  if (!(std::isfinite(o.weight) && o.weight > 0))
    throw Error("LSD: control weight must be positive, found " + std::to_string(o.weight));
  if (o.iterations < 0)
    throw Error("LSD: iterations must not be negative");
  if (controls.size() < 3)
    throw Error("LSD: at least 3 control points are needed, found " + std::to_string(controls.size()));
  const Eigen::Index n = mesh.V.rows();
  rings_ = vertexNeighbors(mesh.F, n);
  const Eigen::SparseMatrix<double> L = uniformLaplacian(mesh.F, n);
  const Eigen::SparseMatrix<double> C = surfacePointMatrix(controls, mesh);
  delta_ = L * mesh.V;
  Lt_ = L.transpose();
  Ct_ = C.transpose();
  const double w2 = o.weight * o.weight;
  poisson_.factor(Lt_ * L + w2 * (Ct_ * C), "LSD");

  if (!o.linearized)
    return;
  // Rows 3i..3i+2: (L V')_i - T_i(V') delta_i; unknowns interleaved (x0 y0 z0 x1 ...).
  std::vector<Eigen::Triplet<double>> t;
  for (Eigen::Index i = 0; i < n; ++i) {
    std::vector<int> ring = rings_[i];
    ring.insert(ring.begin(), static_cast<int>(i));
    const int k = static_cast<int>(ring.size());
    Eigen::MatrixXd A(3 * k, 7);
    for (int r = 0; r < k; ++r) {
      const Eigen::Vector3d v = mesh.V.row(ring[r]);
      A.block<3, 7>(3 * r, 0) << v.x(), 0, v.z(), -v.y(), 1, 0, 0, //
          v.y(), -v.z(), 0, v.x(), 0, 1, 0,                          //
          v.z(), v.y(), -v.x(), 0, 0, 0, 1;
    }
    // (s, h, t) = pinv(A) b, with b the stacked new 1-ring positions.
    const Eigen::MatrixXd P = (A.transpose() * A).ldlt().solve(A.transpose());
    const Eigen::MatrixXd M = similarityOf(delta_.row(i).transpose()) * P.topRows(4); // 3 x 3k
    for (int r = 0; r < k; ++r)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          if (M(a, 3 * r + b) != 0)
            t.emplace_back(3 * i + a, 3 * ring[r] + b, -M(a, 3 * r + b));
    for (Eigen::SparseMatrix<double>::InnerIterator it(Lt_, i); it; ++it) // row i of L
      for (int a = 0; a < 3; ++a)
        t.emplace_back(3 * i + a, 3 * it.row() + a, it.value());
  }
  Eigen::SparseMatrix<double> A3(3 * n, 3 * n);
  A3.setFromTriplets(t.begin(), t.end());
  std::vector<Eigen::Triplet<double>> tc;
  for (int c = 0; c < C.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(C, c); it; ++it)
      for (int a = 0; a < 3; ++a)
        tc.emplace_back(3 * it.row() + a, 3 * it.col() + a, it.value());
  Eigen::SparseMatrix<double> C3(3 * C.rows(), 3 * n);
  C3.setFromTriplets(tc.begin(), tc.end());
  C3t_ = C3.transpose();
  linear_.factor(Eigen::SparseMatrix<double>(A3.transpose() * A3) + w2 * (C3t_ * C3), "LSD (linearised)");
}

Eigen::MatrixX3d LsdSolver::rotatedDelta(const Eigen::MatrixX3d& cur) const
{
  Eigen::MatrixX3d out(delta_.rows(), 3);
  for (Eigen::Index i = 0; i < delta_.rows(); ++i) {
    // Best similarity of the 1-ring (with the vertex): polar decomposition of the covariance.
    const auto& ring = rings_[i];
    const Eigen::Vector3d p0 = mesh_.V.row(i), q0 = cur.row(i);
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    double ss = 0, st = 0;
    for (int j : ring) {
      const Eigen::Vector3d p = mesh_.V.row(j).transpose() - p0, q = cur.row(j).transpose() - q0;
      H += q * p.transpose();
      ss += p.squaredNorm();
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
    D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
    const Eigen::Matrix3d R = svd.matrixU() * D * svd.matrixV().transpose();
    st = (svd.singularValues().asDiagonal() * D).trace();
    const double s = ss > 0 ? st / ss : 1.0;
    out.row(i) = (s * (R * delta_.row(i).transpose())).transpose();
  }
  return out;
}

Eigen::MatrixX3d LsdSolver::solve(const Eigen::MatrixX3d& targets) const
{
  if (targets.rows() != Ct_.cols())
    throw Error("LSD: " + std::to_string(Ct_.cols()) + " control points but " + std::to_string(targets.rows()) +
                " targets");
  if (!targets.allFinite())
    throw Error("LSD: control targets contain NaN or infinite coordinates");
  const double w2 = options_.weight * options_.weight;
  const Eigen::Index n = mesh_.V.rows();
  Eigen::MatrixX3d cur;
  if (options_.linearized) {
    Eigen::VectorXd t3(3 * targets.rows());
    for (Eigen::Index c = 0; c < targets.rows(); ++c)
      t3.segment<3>(3 * c) = targets.row(c).transpose();
    const Eigen::VectorXd x = linear_.solve(w2 * (C3t_ * t3));
    cur.resize(n, 3);
    for (Eigen::Index i = 0; i < n; ++i)
      cur.row(i) = x.segment<3>(3 * i).transpose();
  } else {
    cur = poisson_.solve(Lt_ * delta_ + w2 * (Ct_ * targets));
  }
  for (int it = 0; it < options_.iterations; ++it)
    cur = poisson_.solve(Lt_ * rotatedDelta(cur) + w2 * (Ct_ * targets));
  return cur;
}

TriangleMesh laplacianSurfaceDeformation(const TriangleMesh& mesh, const std::vector<SurfacePoint>& controls,
                                         const Eigen::MatrixX3d& targets, const LsdOptions& options)
{
  const LsdSolver solver(mesh, controls, options);
  TriangleMesh out = mesh;
  out.V = solver.solve(targets);
  return out;
}

} // namespace tagmesh
