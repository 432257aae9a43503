#include "tagmesh/deformation/TetLaplacian.h"

#include "tagmesh/deformation/FemExport.h"
#include "tagmesh/segmentation/Error.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace tagmesh {
namespace {

// The edges of a tet as (i, j, k, l): edge ij, opposite edge kl.
constexpr int kEdges[6][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 2, 0}, {2, 3, 0, 1}};

Eigen::Vector3d circumcentre(const Eigen::Vector3d p[4])
{
  Eigen::Matrix3d A;
  Eigen::Vector3d b;
  for (int i = 1; i < 4; ++i) {
    A.row(i - 1) = 2 * (p[i] - p[0]).transpose();
    b[i - 1] = p[i].squaredNorm() - p[0].squaredNorm();
  }
  return A.fullPivLu().solve(b);
}

Eigen::Vector3d triangleCircumcentre(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d ab = b - a, ac = c - a, n = ab.cross(ac);
  return a + (ac.squaredNorm() * n.cross(ab) + ab.squaredNorm() * ac.cross(n)) / (2 * n.squaredNorm());
}

} // namespace

Eigen::SparseMatrix<double> tetCotangentLaplacian(const TetMesh& m)
{
  const Eigen::Index n = m.V.rows();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(m.T.rows()) * 24);
  for (Eigen::Index e = 0; e < m.T.rows(); ++e) {
    Eigen::Vector3d p[4];
    for (int k = 0; k < 4; ++k)
      p[k] = m.V.row(m.T(e, k)).transpose();
    for (const auto& E : kEdges) {
      const int i = E[0], j = E[1], k = E[2], l = E[3];
      // Dihedral angle at edge kl: between the faces (k, l, i) and (k, l, j).
      const Eigen::Vector3d d = (p[l] - p[k]).normalized();
      Eigen::Vector3d a = p[i] - p[k], b = p[j] - p[k];
      a -= a.dot(d) * d;
      b -= b.dot(d) * d;
      const double cosT = a.normalized().dot(b.normalized());
      const double sinT = a.normalized().cross(b.normalized()).norm();
      if (!(sinT > 0))
        throw Error("tet Laplacian: tetrahedron " + std::to_string(e) + " is degenerate");
      const double w = (p[l] - p[k]).norm() * cosT / sinT / 6.0;
      const int vi = m.T(e, i), vj = m.T(e, j);
      t.emplace_back(vi, vj, w);
      t.emplace_back(vj, vi, w);
      t.emplace_back(vi, vi, -w);
      t.emplace_back(vj, vj, -w);
    }
  }
  Eigen::SparseMatrix<double> L(n, n);
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

Eigen::VectorXd tetMassDiagonal(const TetMesh& m, DualCell cell)
{
  Eigen::VectorXd M = Eigen::VectorXd::Zero(m.V.rows());
  for (Eigen::Index e = 0; e < m.T.rows(); ++e) {
    Eigen::Vector3d p[4];
    for (int k = 0; k < 4; ++k)
      p[k] = m.V.row(m.T(e, k)).transpose();
    const double vol = std::abs((p[1] - p[0]).dot((p[2] - p[0]).cross(p[3] - p[0]))) / 6.0;
    const Eigen::Vector3d c = circumcentre(p);
    // Barycentric coordinates of the circumcentre: inside when all are non-negative.
    Eigen::Matrix3d A;
    for (int k = 1; k < 4; ++k)
      A.col(k - 1) = p[k] - p[0];
    const Eigen::Vector3d bc = A.fullPivLu().solve(c - p[0]);
    bool inside = bc.minCoeff() >= -1e-12 && bc.sum() <= 1 + 1e-12;
    // Well centred: also every face's circumcentre within its face (acute faces).
    for (int f = 0; f < 4 && inside; ++f) {
      const Eigen::Vector3d a = p[(f + 1) % 4], b = p[(f + 2) % 4], q = p[(f + 3) % 4];
      const Eigen::Vector3d o = triangleCircumcentre(a, b, q);
      const Eigen::Vector3d n = (b - a).cross(q - a);
      for (const auto& [u, v] : {std::pair{a, b}, std::pair{b, q}, std::pair{q, a}})
        inside = inside && (v - u).cross(o - u).dot(n) >= -1e-12 * n.squaredNorm();
    }
    if (cell == DualCell::Barycentric || !inside) {
      for (int k = 0; k < 4; ++k)
        M[m.T(e, k)] += vol / 4;
      continue;
    }
    // Voronoi part of vertex i: over its three edges ij, the pyramids from the edge midpoint
    // through the dual quadrilateral (midpoint, face circumcentres, tet circumcentre).
    for (const auto& E : kEdges)
      for (int side = 0; side < 2; ++side) {
        const int i = side ? E[1] : E[0], j = side ? E[0] : E[1], k = E[2], l = E[3];
        const Eigen::Vector3d mid = 0.5 * (p[i] + p[j]);
        const Eigen::Vector3d fk = triangleCircumcentre(p[i], p[j], p[k]);
        const Eigen::Vector3d fl = triangleCircumcentre(p[i], p[j], p[l]);
        // Dual quadrilateral (convex in a well-centred tetrahedron): its area, times the half
        // edge length, over 3.
        const double area = 0.5 * ((fk - mid).cross(c - mid).norm() + (c - mid).cross(fl - mid).norm());
        M[m.T(e, i)] += area * 0.5 * (p[j] - p[i]).norm() / 3.0;
      }
  }
  return M;
}

Eigen::SparseMatrix<double> tetBoundaryFlux(const TetMesh& m)
{
  // Boundary faces with their tetrahedron.
  static const int face[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  std::map<std::array<int, 3>, std::pair<int, int>> seen; // sorted face -> (count, tet * 4 + local face)
  for (Eigen::Index t = 0; t < m.T.rows(); ++t)
    for (int f = 0; f < 4; ++f) {
      std::array<int, 3> key{m.T(t, face[f][0]), m.T(t, face[f][1]), m.T(t, face[f][2])};
      std::sort(key.begin(), key.end());
      auto& e = seen[key];
      ++e.first;
      e.second = static_cast<int>(t) * 4 + f;
    }
  std::vector<Eigen::Triplet<double>> trip;
  for (const auto& [key, e] : seen) {
    if (e.first != 1)
      continue;
    const int t = e.second / 4, f = e.second % 4;
    Eigen::Vector3d p[4];
    for (int k = 0; k < 4; ++k)
      p[k] = m.V.row(m.T(t, k)).transpose();
    const double vol = (p[1] - p[0]).dot((p[2] - p[0]).cross(p[3] - p[0])) / 6.0;
    // Gradients of the tet's hat functions: grad phi_k = -(outward area vector of the face
    // opposite k) / (3 vol).
    Eigen::Vector3d grad[4];
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d a = p[face[k][0]], b = p[face[k][1]], c = p[face[k][2]];
      grad[k] = -0.5 * (b - a).cross(c - a) / (3 * vol);
    }
    const Eigen::Vector3d a = p[face[f][0]], b = p[face[f][1]], c = p[face[f][2]];
    const Eigen::Vector3d areaVector = 0.5 * (b - a).cross(c - a); // outward, |.| = area
    for (int q = 0; q < 3; ++q)
      for (int k = 0; k < 4; ++k)
        trip.emplace_back(m.T(t, face[f][q]), m.T(t, k), areaVector.dot(grad[k]) / 3.0);
  }
  Eigen::SparseMatrix<double> N(m.V.rows(), m.V.rows());
  N.setFromTriplets(trip.begin(), trip.end());
  return N;
}

std::vector<bool> tetBoundaryVertices(const TetMesh& m)
{
  std::vector<bool> out(m.V.rows(), false);
  const Eigen::MatrixX3i F = boundaryFaces(m);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      out[F(f, k)] = true;
  return out;
}

} // namespace tagmesh
