#pragma once
// A box of tetrahedra: `cells` cubes along each axis, each split into six tetrahedra along its
// main diagonal (Kuhn subdivision, conforming across cubes), from `origin` over `size` mm.
// The test object of the volumetric methods (the muscle slab).
#include "tagmesh/deformation/TetMesh.h"

namespace tagmesh {

/// Vertex (i, j, k) has id i + (cells.x + 1) * (j + (cells.y + 1) * k). Throws Error for a
/// non-positive size or cell count.
TetMesh boxTetMesh(const Eigen::Vector3d& size, const Eigen::Vector3i& cells,
                   const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());

} // namespace tagmesh
