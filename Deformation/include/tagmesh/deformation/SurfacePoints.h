#pragma once
// Points on a triangle mesh: a vertex, or a point inside a triangle given by barycentric
// coordinates. Control points and anchors of the Laplacian methods are SurfacePoints, so
// landmarks need not sit on vertices.
#include "tagmesh/deformation/TriangleMesh.h"

#include <Eigen/Sparse>

#include <vector>

namespace tagmesh {

struct SurfacePoint {
  int triangle = -1;   ///< triangle id, or -1 for a vertex
  int vertex = -1;     ///< vertex id when triangle == -1
  double u = 0, v = 0; ///< position = (1-u-v) V[f0] + u V[f1] + v V[f2]

  static SurfacePoint atVertex(int i) { return {-1, i, 0, 0}; }
  static SurfacePoint inTriangle(int f, double u, double v) { return {f, -1, u, v}; }
};

/// m x n sparse matrix C with C * V = the points' positions (one row per point).
/// Throws Error for ids out of range or barycentric coordinates outside the triangle.
Eigen::SparseMatrix<double> surfacePointMatrix(const std::vector<SurfacePoint>& points, const TriangleMesh& mesh);

/// Positions of the points on `mesh` (m x 3).
Eigen::MatrixX3d surfacePointPositions(const std::vector<SurfacePoint>& points, const TriangleMesh& mesh);

/// The point of triangle `f` closest to q's barycentric coordinates (q on or near the
/// triangle; coordinates clamped into it).
SurfacePoint surfacePointIn(const TriangleMesh& mesh, int f, const Eigen::Vector3d& q);

/// Every `stride`-th vertex (0, stride, 2 stride, ...), as anchors for LSO pass 1.
std::vector<SurfacePoint> strideVertices(int vertexCount, int stride);
/// `count` vertices spread evenly by farthest-point sampling (Euclidean), from vertex 0.
std::vector<SurfacePoint> farthestPointVertices(const TriangleMesh& mesh, int count);

} // namespace tagmesh
