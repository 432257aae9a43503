#pragma once
// Points embedded in a tetrahedral mesh: the containing tetrahedron and the point's
// barycentric coordinates there (x = sum b_k V[T(t, k)]), as FEM codes take material
// markers. A point outside every tetrahedron gets tet -1 and its distance to the mesh.
#include "tagmesh/deformation/TetMesh.h"

#include <vector>

namespace tagmesh {

struct TetPoint {
  int tet = -1;
  Eigen::Vector4d bary = Eigen::Vector4d::Zero();
  double outside = 0; ///< when tet == -1: mm to the nearest node (how far out the point is)
};

/// `tolerance`: barycentric slack that still counts as inside (points on shared faces).
std::vector<TetPoint> embedInTets(const TetMesh& mesh, const Eigen::MatrixX3d& points, double tolerance = 1e-9);

} // namespace tagmesh
