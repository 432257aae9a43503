#pragma once
// Discrete Laplacians of a triangle mesh (n = #V). Sign convention: (L V)_i = v_i - (weighted
// mean of the neighbours), i.e. L = I - D^-1 W, so L V points from the neighbours' centroid to
// the vertex (outwards on a convex surface).
#include "tagmesh/deformation/TriangleMesh.h"

#include <Eigen/Sparse>

#include <vector>

namespace tagmesh {

// The uniform (umbrella) Laplacian I - D^-1 N and the one-rings: MeshConnectivity.h.

/// Row-normalised cotangent Laplacian I - D^-1 W, w_ij = (cot a_ij + cot b_ij) / 2 (clamped
/// at 1e-6 so that obtuse configurations keep a positive weight). Its rows applied to V give
/// mean-curvature normals scaled by the neighbourhood size (Nealen et al. 2006).
Eigen::SparseMatrix<double> cotangentLaplacian(const TriangleMesh& mesh);

struct MeshConnectivity;

/// L_c V of cotangentLaplacian(), computed edge by edge without building the matrix.
Eigen::MatrixX3d cotangentDelta(const TriangleMesh& mesh, const MeshConnectivity& connectivity);

/// Unit normal of triangle f (zero for a degenerate triangle).
Eigen::Vector3d faceNormal(const TriangleMesh& mesh, int f);

/// Unit vertex normals: area-weighted sums of the incident triangles' normals.
Eigen::MatrixX3d vertexNormals(const TriangleMesh& mesh);

} // namespace tagmesh
