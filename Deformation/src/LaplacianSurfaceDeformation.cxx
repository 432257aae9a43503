#include "tagmesh/deformation/LaplacianSurfaceDeformation.h"

#include "tagmesh/deformation/Similarity.h"
#include "tagmesh/segmentation/Error.h"

#include <Eigen/Dense>

#include <cmath>

namespace tagmesh {
namespace {

void checkOptions(const LsdOptions& o, std::size_t controls)
{
  if (!(std::isfinite(o.weight) && o.weight > 0))
    throw Error("LSD: control weight must be positive, found " + std::to_string(o.weight));
  if (o.iterations < 0)
    throw Error("LSD: iterations must not be negative");
  if (controls < 3)
    throw Error("LSD: at least 3 control points are needed, found " + std::to_string(controls));
}

/// delta_i rotated and scaled by the similarity that best maps vertex i's original 1-ring
/// (relative to i) onto its current one: polar decomposition of the covariance (Umeyama).
Eigen::MatrixX3d rotatedDelta(const TriangleMesh& mesh, const MeshConnectivity& c, const Eigen::MatrixX3d& delta,
                              const Eigen::MatrixX3d& cur)
{
  Eigen::MatrixX3d out(delta.rows(), 3);
  for (Eigen::Index i = 0; i < delta.rows(); ++i) {
    const Eigen::Vector3d p0 = mesh.V.row(i), q0 = cur.row(i);
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    double ss = 0;
    for (int k = c.ringStart[i]; k < c.ringStart[i + 1]; ++k) {
      const int j = c.ring[k];
      const Eigen::Vector3d p = mesh.V.row(j).transpose() - p0, q = cur.row(j).transpose() - q0;
      H.noalias() += q * p.transpose();
      ss += p.squaredNorm();
    }
    Eigen::Matrix3d R;
    double sigma = 0; // trace of Sigma D
    // Fast path: H = R (H^T H)^(1/2) from the closed-form eigen-decomposition of H^T H when H
    // is well conditioned and a proper rotation; the SVD otherwise (flat or flipped rings).
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(H.transpose() * H);
    const Eigen::Vector3d lambda = es.eigenvalues();
    if (H.determinant() > 0 && lambda[0] > 1e-6 * lambda[2]) {
      const Eigen::Vector3d sv = lambda.cwiseSqrt();
      R = H * es.eigenvectors() * sv.cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
      sigma = sv.sum();
    } else {
      const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
      D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
      R = svd.matrixU() * D * svd.matrixV().transpose();
      sigma = (svd.singularValues().asDiagonal() * D).trace();
    }
    const double s = ss > 0 ? sigma / ss : 1.0;
    out.row(i) = (s * (R * delta.row(i).transpose())).transpose();
  }
  return out;
}

/// Sorkine's linearised system: rows 3i..3i+2 are (L V')_i - T_i(V') delta_i, unknowns
/// interleaved (x0 y0 z0 x1 ...), plus the weighted control rows; normal equations.
Eigen::MatrixX3d linearizedSolve(const TriangleMesh& mesh, const ConstrainedLaplacian& system,
                                 const Eigen::MatrixX3d& delta, const Eigen::MatrixX3d& targets)
{
  const MeshConnectivity& c = system.connectivity();
  const Eigen::Index n = mesh.V.rows();
  std::vector<Eigen::Triplet<double>> t;
  for (Eigen::Index i = 0; i < n; ++i) {
    std::vector<int> ring = {static_cast<int>(i)};
    ring.insert(ring.end(), c.ring.begin() + c.ringStart[i], c.ring.begin() + c.ringStart[i + 1]);
    const int k = static_cast<int>(ring.size());
    Eigen::MatrixXd A(3 * k, 7);
    for (int r = 0; r < k; ++r) {
      const Eigen::Vector3d v = mesh.V.row(ring[r]);
      A.block<3, 7>(3 * r, 0) << v.x(), 0, v.z(), -v.y(), 1, 0, 0, //
          v.y(), -v.z(), 0, v.x(), 0, 1, 0,                          //
          v.z(), v.y(), -v.x(), 0, 0, 0, 1;
    }
    // (s, h, t) = pinv(A) b with b the stacked new 1-ring; T delta = D(delta) (s, h).
    const Eigen::MatrixXd P = (A.transpose() * A).ldlt().solve(A.transpose());
    const Eigen::Vector3d d = delta.row(i);
    Eigen::Matrix<double, 3, 4> D;
    D << d.x(), 0, d.z(), -d.y(), d.y(), -d.z(), 0, d.x(), d.z(), d.y(), -d.x(), 0;
    const Eigen::MatrixXd M = D * P.topRows(4);
    for (int r = 0; r < k; ++r)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          if (M(a, 3 * r + b) != 0)
            t.emplace_back(3 * i + a, 3 * ring[r] + b, -M(a, 3 * r + b));
    for (Eigen::SparseMatrix<double>::InnerIterator it(c.Lt, i); it; ++it) // row i of L
      for (int a = 0; a < 3; ++a)
        t.emplace_back(3 * i + a, 3 * it.row() + a, it.value());
  }
  Eigen::SparseMatrix<double> A3(3 * n, 3 * n);
  A3.setFromTriplets(t.begin(), t.end());
  const Eigen::VectorXd& s = system.scales();
  const Eigen::SparseMatrix<double> C = s.asDiagonal() * surfacePointMatrix(system.points(), mesh);
  std::vector<Eigen::Triplet<double>> tc;
  for (int col = 0; col < C.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(C, col); it; ++it)
      for (int a = 0; a < 3; ++a)
        tc.emplace_back(3 * it.row() + a, 3 * it.col() + a, it.value());
  Eigen::SparseMatrix<double> C3(3 * C.rows(), 3 * n);
  C3.setFromTriplets(tc.begin(), tc.end());
  const Eigen::SparseMatrix<double> C3t = C3.transpose();
  const double w2 = system.weight() * system.weight();
  SparseCholesky chol;
  chol.factor(Eigen::SparseMatrix<double>(A3.transpose() * A3) + w2 * (C3t * C3), "LSD (linearised)");
  Eigen::VectorXd t3(3 * targets.rows());
  for (Eigen::Index k = 0; k < targets.rows(); ++k)
    t3.segment<3>(3 * k) = s(k) * targets.row(k).transpose();
  const Eigen::VectorXd x = chol.solve(w2 * (C3t * t3));
  Eigen::MatrixX3d V(n, 3);
  for (Eigen::Index i = 0; i < n; ++i)
    V.row(i) = x.segment<3>(3 * i).transpose();
  return V;
}

} // namespace

Eigen::MatrixX3d laplacianSurfaceDeformation(const TriangleMesh& mesh, const ConstrainedLaplacian& system,
                                             const Eigen::MatrixX3d& targets, const LsdOptions& o)
{
  checkOptions(o, system.points().size());
  const MeshConnectivity& c = system.connectivity();
  const Eigen::MatrixX3d delta = c.L * mesh.V;
  Eigen::MatrixX3d cur;
  if (o.linearized) {
    cur = linearizedSolve(mesh, system, delta, targets);
  } else {
    // Start with every T_i = the controls' global similarity (exact when the controls move
    // rigidly or by a similarity); identity when the controls are too degenerate to give one.
    Eigen::Matrix3d T = Eigen::Matrix3d::Identity();
    try {
      const Similarity g = estimateSimilarity(surfacePointPositions(system.points(), mesh), targets);
      T = g.scale * g.rotation;
    } catch (const Error&) {
    }
    cur = system.solve(delta * T.transpose(), targets);
  }
  for (int it = 0; it < o.iterations; ++it)
    cur = system.solve(rotatedDelta(mesh, c, delta, cur), targets);
  return cur;
}

TriangleMesh laplacianSurfaceDeformation(const TriangleMesh& mesh, const std::vector<SurfacePoint>& controls,
                                         const Eigen::MatrixX3d& targets, const LsdOptions& o)
{
  checkOptions(o, controls.size());
  const ConstrainedLaplacian system(MeshConnectivity::build(mesh.F, mesh.V.rows()), mesh, controls, o.weight, "LSD");
  TriangleMesh out = mesh;
  out.V = laplacianSurfaceDeformation(mesh, system, targets, o);
  return out;
}

} // namespace tagmesh
