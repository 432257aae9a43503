#pragma once
// The Laplacian of a tetrahedral mesh (after the volumetric Laplacian deformation of the
// cosmetic-surgery review): cotangent edge weights from the dihedral angles of the incident
// tetrahedra, and a diagonal mass matrix of dual-cell volumes, so that L = M^-1 Ls.
// Sign convention (as libigl's cotmatrix): Ls(i, j) = w_ij >= 0 for an edge, Ls(i, i) =
// -sum_j w_ij; Ls is symmetric, its rows sum to zero, and it is negative semi-definite.
#include "tagmesh/deformation/TetMesh.h"

#include <Eigen/Sparse>

namespace tagmesh {

/// w_ij = 1/6 sum over the tetrahedra holding edge ij of |e_kl| cot(theta_kl), e_kl the
/// opposite edge and theta_kl the dihedral angle there. #V x #V.
Eigen::SparseMatrix<double> tetCotangentLaplacian(const TetMesh& mesh);

enum class DualCell {
  Barycentric, ///< a quarter of each incident tetrahedron's volume
  Voronoi,     ///< circumcentric dual cells in well-centred tetrahedra (circumcentres of the
               ///< tetrahedron and its faces inside them); the others are split barycentrically
               ///< (their Voronoi parts would be negative)
};

/// Dual-cell volume of every vertex (#V), summing to the mesh volume.
Eigen::VectorXd tetMassDiagonal(const TetMesh& mesh, DualCell cell = DualCell::Voronoi);

/// The boundary flux term N: (N f)_i = sum over the boundary faces at i of area/3 times the
/// outward normal derivative of the piecewise-linear f in the face's tetrahedron. Ls + N
/// vanishes on linear fields at every vertex, boundary ones included (by Green's identity),
/// so the bi-Laplacian built from it reproduces affine maps exactly.
Eigen::SparseMatrix<double> tetBoundaryFlux(const TetMesh& mesh);

/// Vertices on the boundary (faces of one tetrahedron only), as a #V mask.
std::vector<bool> tetBoundaryVertices(const TetMesh& mesh);

} // namespace tagmesh
