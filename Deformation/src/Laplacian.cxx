#include "tagmesh/deformation/Laplacian.h"

#include "tagmesh/segmentation/Error.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace tagmesh {

std::vector<std::vector<int>> vertexNeighbors(const Eigen::MatrixX3i& F, Eigen::Index n)
{
  std::vector<std::vector<int>> nb(n);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      nb[a].push_back(b);
      nb[b].push_back(a);
    }
  for (Eigen::Index i = 0; i < n; ++i) {
    auto& v = nb[i];
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    if (v.empty())
      throw Error("mesh vertex " + std::to_string(i) + " belongs to no triangle (remove unused vertices first)");
  }
  return nb;
}

Eigen::SparseMatrix<double> uniformLaplacian(const Eigen::MatrixX3i& F, Eigen::Index n)
{
  const auto nb = vertexNeighbors(F, n);
  std::vector<Eigen::Triplet<double>> t;
  for (Eigen::Index i = 0; i < n; ++i) {
    t.emplace_back(i, i, 1.0);
    const double w = 1.0 / nb[i].size();
    for (int j : nb[i])
      t.emplace_back(i, j, -w);
  }
  Eigen::SparseMatrix<double> L(n, n);
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

Eigen::SparseMatrix<double> cotangentLaplacian(const TriangleMesh& m)
{
  const Eigen::Index n = m.V.rows();
  vertexNeighbors(m.F, n); // same input checks as the uniform one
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
