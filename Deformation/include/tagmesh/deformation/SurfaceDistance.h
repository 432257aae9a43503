#pragma once
// Distances between surfaces: for each vertex of one mesh, the distance to the closest point
// of another (VTK cell locator), and the summary figures the fit reports.
#include "tagmesh/deformation/TriangleMesh.h"

namespace tagmesh {

/// Distance of every vertex of `from` to the surface `to` (#V of from).
Eigen::VectorXd vertexToSurfaceDistances(const TriangleMesh& from, const TriangleMesh& to);

struct SurfaceDistanceStats {
  double mean = 0;       ///< mean over the vertices of `from`
  double rms = 0;
  double hausdorff = 0;  ///< symmetric: max of both one-sided maxima
};

SurfaceDistanceStats surfaceDistance(const TriangleMesh& from, const TriangleMesh& to);

} // namespace tagmesh
