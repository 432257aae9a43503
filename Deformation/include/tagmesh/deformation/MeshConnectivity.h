#pragma once
// Everything about a triangle mesh that depends only on its triangles (not on vertex
// positions), computed once and shared by every Laplacian solve on meshes with those
// triangles: one-rings, vertex-face incidence, the edge list with its faces, the uniform
// Laplacian L_u and L_u^T L_u. A fit builds it once per model.
#include "tagmesh/deformation/TriangleMesh.h"

#include <Eigen/Sparse>

#include <memory>
#include <vector>

namespace tagmesh {

struct MeshConnectivity {
  Eigen::Index vertexCount = 0;
  Eigen::MatrixX3i F;
  std::vector<int> ringStart, ring;             ///< CSR: neighbours of i are ring[ringStart[i] .. ringStart[i+1])
  std::vector<int> faceStart, vertexFaces;      ///< CSR: triangles incident to vertex i
  std::vector<Eigen::Vector2i> edges;           ///< unique edges (a < b)
  std::vector<Eigen::Vector2i> edgeFaces;       ///< the (up to) two triangles of each edge, -1 when absent
  Eigen::SparseMatrix<double> L, Lt, LtL;       ///< uniform Laplacian I - D^-1 N, its transpose, L^T L
  /// Fill-reducing ordering (AMD) of the pattern of L^T L, which every constrained system of
  /// these triangles shares (constraint couplings stay inside triangles, hence inside it).
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> ordering;

  /// L^T L + w^2 C^T C, written into L^T L's pattern (C: points on these triangles).
  Eigen::SparseMatrix<double> constrainedNormalMatrix(const Eigen::SparseMatrix<double>& C, double w2) const;

  int ringSize(Eigen::Index i) const { return ringStart[i + 1] - ringStart[i]; }

  /// Throws Error on out-of-range indices or a vertex in no triangle.
  static std::shared_ptr<const MeshConnectivity> build(const Eigen::MatrixX3i& F, Eigen::Index vertexCount);
};

} // namespace tagmesh
