#pragma once
// Face-connected pieces of a tetrahedral mesh. Mesh generation can leave a stray tetrahedron
// or two apart from the body (CGAL's Mesh_3 next to tightly protected features); an FEM
// model is one body, so those fragments are dropped.
#include "tagmesh/deformation/TetMesh.h"

namespace tagmesh {

/// The largest set of tetrahedra connected through shared faces, with only the nodes it
/// uses (renumbered in their old order). `dropped` (optional) receives the number of
/// tetrahedra left out.
TetMesh largestTetComponent(const TetMesh& mesh, int* dropped = nullptr);

} // namespace tagmesh
