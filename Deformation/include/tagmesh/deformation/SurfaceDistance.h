#pragma once
// Distances between surfaces: for each vertex of one mesh, the distance to the closest point
// of another (VTK cell locator), and the summary figures the fit reports.
#include "tagmesh/deformation/SurfacePoints.h"
#include "tagmesh/deformation/TriangleMesh.h"

#include <vector>

namespace tagmesh {

/// Closest point to p on triangle (a, b, c).
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c);

/// Closest point of `surface` to every row of P (N x 3).
Eigen::MatrixX3d closestPointsOnSurface(const Eigen::MatrixX3d& P, const TriangleMesh& surface);

/// Embeds points (N x 3) in `surface` at their closest points (triangle + barycentric).
std::vector<SurfacePoint> embedOnSurface(const Eigen::MatrixX3d& P, const TriangleMesh& surface);

/// Distance of every vertex of `from` to the surface `to` (#V of from).
Eigen::VectorXd vertexToSurfaceDistances(const TriangleMesh& from, const TriangleMesh& to);

struct SurfaceDistanceStats {
  double mean = 0;       ///< mean over the vertices of `from`
  double rms = 0;
  double hausdorff = 0;  ///< symmetric: max of both one-sided maxima
};

SurfaceDistanceStats surfaceDistance(const TriangleMesh& from, const TriangleMesh& to);

} // namespace tagmesh
