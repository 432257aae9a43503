#pragma once
// The generic LV model of ExampleData: the generic shell segmented on a 1 mm voxel grid,
// surfaced by marching cubes and decimated to a target vertex count, so that it is
// triangulated the way segmentation-derived meshes are (irregular, some thin triangles).
// Model frame: mm, z = long axis from apex to base, base plane z = 0.
#include "tagmesh/deformation/TriangleMesh.h"
#include "tagmesh/phantom/LVShape.h"

namespace tagmesh::phantom {

TriangleMesh makeGenericModel(const LVShape& shape, int targetVertices = 2800);

} // namespace tagmesh::phantom
