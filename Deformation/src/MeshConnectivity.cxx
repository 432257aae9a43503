#include "tagmesh/deformation/MeshConnectivity.h"

#include "tagmesh/segmentation/Error.h"

#include <Eigen/OrderingMethods>

#include <algorithm>

namespace tagmesh {

std::shared_ptr<const MeshConnectivity> MeshConnectivity::build(const Eigen::MatrixX3i& F, Eigen::Index n)
{
  auto c = std::make_shared<MeshConnectivity>();
  c->vertexCount = n;
  c->F = F;
  if (F.size() && (F.minCoeff() < 0 || F.maxCoeff() >= n))
    throw Error("mesh has a triangle with a vertex index out of range (mesh has " + std::to_string(n) + " vertices)");
  // Directed half-edges (a, b, face) sorted by (min, max): equal keys are the same edge.
  struct HalfEdge {
    int a, b, face;
  };
  std::vector<HalfEdge> he;
  he.reserve(F.rows() * 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      he.push_back({std::min(a, b), std::max(a, b), static_cast<int>(f)});
    }
  std::sort(he.begin(), he.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.face < y.face;
  });
  std::vector<int> degree(n, 0);
  for (std::size_t k = 0; k < he.size();) {
    std::size_t e = k;
    while (e < he.size() && he[e].a == he[k].a && he[e].b == he[k].b)
      ++e;
    c->edges.emplace_back(he[k].a, he[k].b);
    c->edgeFaces.emplace_back(he[k].face, e - k > 1 ? he[k + 1].face : -1);
    ++degree[he[k].a];
    ++degree[he[k].b];
    k = e;
  }
  c->ringStart.assign(n + 1, 0);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (degree[i] == 0)
      throw Error("mesh vertex " + std::to_string(i) + " belongs to no triangle (remove unused vertices first)");
    c->ringStart[i + 1] = c->ringStart[i] + degree[i];
  }
  c->ring.resize(c->ringStart[n]);
  std::vector<int> fill(c->ringStart.begin(), c->ringStart.end() - 1);
  for (const auto& e : c->edges) {
    c->ring[fill[e[0]]++] = e[1];
    c->ring[fill[e[1]]++] = e[0];
  }
  for (Eigen::Index i = 0; i < n; ++i)
    std::sort(c->ring.begin() + c->ringStart[i], c->ring.begin() + c->ringStart[i + 1]);
  // Vertex -> faces.
  c->faceStart.assign(n + 1, 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      ++c->faceStart[F(f, k) + 1];
  for (Eigen::Index i = 0; i < n; ++i)
    c->faceStart[i + 1] += c->faceStart[i];
  c->vertexFaces.resize(c->faceStart[n]);
  std::vector<int> ff(c->faceStart.begin(), c->faceStart.end() - 1);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      c->vertexFaces[ff[F(f, k)]++] = static_cast<int>(f);
  // Uniform Laplacian, built column-major directly (row i: 1 on the diagonal, -1/d_i on the ring).
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(n + c->ring.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    t.emplace_back(i, i, 1.0);
    const double w = -1.0 / c->ringSize(i);
    for (int k = c->ringStart[i]; k < c->ringStart[i + 1]; ++k)
      t.emplace_back(i, c->ring[k], w);
  }
  c->L.resize(n, n);
  c->L.setFromTriplets(t.begin(), t.end());
  c->Lt = c->L.transpose();
  c->LtL = c->Lt * c->L;
  c->LtL.makeCompressed();
  Eigen::AMDOrdering<int> amd;
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse;
  amd(c->LtL.selfadjointView<Eigen::Lower>(), inverse); // Eigen's orderings return P^-1
  c->ordering = inverse.inverse();
  return c;
}

Eigen::SparseMatrix<double> MeshConnectivity::constrainedNormalMatrix(const Eigen::SparseMatrix<double>& C,
                                                                      double w2) const
{
  Eigen::SparseMatrix<double> A = LtL;
  const Eigen::SparseMatrix<double, Eigen::RowMajor> Cr = C;
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  double* values = A.valuePtr();
  for (Eigen::Index r = 0; r < Cr.rows(); ++r)
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator a(Cr, r); a; ++a)
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator b(Cr, r); b; ++b) {
        // Entry (a.col(), b.col()) in column b.col(): binary search of its row index.
        const int col = static_cast<int>(b.col()), row = static_cast<int>(a.col());
        const int* begin = inner + outer[col];
        const int* end = inner + outer[col + 1];
        const int* it = std::lower_bound(begin, end, row);
        if (it == end || *it != row)
          throw Error("constrained Laplacian: a constraint couples vertices " + std::to_string(row) + " and " +
                      std::to_string(col) + " that share no triangle");
        values[it - inner] += w2 * a.value() * b.value();
      }
  return A;
}

} // namespace tagmesh
