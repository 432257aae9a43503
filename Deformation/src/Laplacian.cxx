#include "tagmesh/deformation/Laplacian.h"

#include "tagmesh/deformation/MeshConnectivity.h"

#include "tagmesh/segmentation/Error.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace tagmesh {

Eigen::MatrixX3d cotangentDelta(const TriangleMesh& m, const MeshConnectivity& c)
{
  // Per edge: w = (cot a + cot b) / 2 over its two triangles, clamped positive as in
  // cotangentLaplacian(); then delta_i = v_i - sum_j w_ij v_j / sum_j w_ij.
  const Eigen::Index n = m.V.rows();
  Eigen::MatrixX3d acc = Eigen::MatrixX3d::Zero(n, 3);
  Eigen::VectorXd wsum = Eigen::VectorXd::Zero(n);
  auto cotOpposite = [&m](int f, int a, int b) {
    int o = m.F(f, 0);
    if (o == a || o == b)
      o = m.F(f, 1);
    if (o == a || o == b)
      o = m.F(f, 2);
    const Eigen::Vector3d ea = m.V.row(a) - m.V.row(o), eb = m.V.row(b) - m.V.row(o);
    const double s = ea.cross(eb).norm();
    return s > 0 ? ea.dot(eb) / s : 0.0;
  };
  for (std::size_t e = 0; e < c.edges.size(); ++e) {
    const int a = c.edges[e][0], b = c.edges[e][1];
    double w = 0;
    for (int k = 0; k < 2; ++k)
      if (c.edgeFaces[e][k] >= 0)
        w += 0.5 * cotOpposite(c.edgeFaces[e][k], a, b);
    w = std::max(w, 1e-6);
    acc.row(a) += w * m.V.row(b);
    acc.row(b) += w * m.V.row(a);
    wsum[a] += w;
    wsum[b] += w;
  }
  return m.V - (acc.array().colwise() / wsum.array()).matrix();
}

Eigen::SparseMatrix<double> cotangentLaplacian(const TriangleMesh& m)
{
  const Eigen::Index n = m.V.rows();
  MeshConnectivity::build(m.F, n); // same input checks as the uniform one
  std::vector<Eigen::Triplet<double>> w;
  w.reserve(m.F.rows() * 6);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      // Angle at corner k is opposite edge (k+1, k+2).
      const int i = m.F(f, k), a = m.F(f, (k + 1) % 3), b = m.F(f, (k + 2) % 3);
      const Eigen::Vector3d ea = m.V.row(a) - m.V.row(i), eb = m.V.row(b) - m.V.row(i);
      const double s = ea.cross(eb).norm();
      const double cot = s > 0 ? ea.dot(eb) / s : 0.0;
      w.emplace_back(a, b, 0.5 * cot);
      w.emplace_back(b, a, 0.5 * cot);
    }
  Eigen::SparseMatrix<double> W(n, n);
  W.setFromTriplets(w.begin(), w.end());
  std::vector<Eigen::Triplet<double>> t;
  for (Eigen::Index i = 0; i < n; ++i) {
    double sum = 0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(W, i); it; ++it)
      sum += std::max(it.value(), 1e-6);
    t.emplace_back(i, i, 1.0);
    for (Eigen::SparseMatrix<double>::InnerIterator it(W, i); it; ++it)
      t.emplace_back(i, it.row(), -std::max(it.value(), 1e-6) / sum);
  }
  Eigen::SparseMatrix<double> L(n, n);
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

Eigen::Vector3d faceNormal(const TriangleMesh& m, int f)
{
  const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
  return (b - a).cross(c - a).normalized(); // Eigen leaves a zero vector zero
}

Eigen::MatrixX3d vertexNormals(const TriangleMesh& m)
{
  Eigen::MatrixX3d N = Eigen::MatrixX3d::Zero(m.V.rows(), 3);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    const Eigen::RowVector3d n = (b - a).cross(c - a).transpose(); // |n| = 2 area
    for (int k = 0; k < 3; ++k)
      N.row(m.F(f, k)) += n;
  }
  for (Eigen::Index i = 0; i < N.rows(); ++i) {
    const double len = N.row(i).norm();
    if (len > 0)
      N.row(i) /= len;
  }
  return N;
}

} // namespace tagmesh
