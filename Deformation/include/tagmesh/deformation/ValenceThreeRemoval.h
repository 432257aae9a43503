#pragma once
// A vertex with only three neighbours is the apex of a tetrahedral cap: where a mesh from a
// segmentation has one, it usually stands off its neighbours' plane (LV_boundary.vtk's one is
// 2.9 mm high on 3.5 mm edges), and LSD, which keeps the Laplacian coordinates, carries that
// spike into the fit. Removing it (its three triangles become one) is the standard fix.
#include "tagmesh/deformation/TriangleMesh.h"

namespace tagmesh {

struct ValenceThreeRemoval {
  TriangleMesh mesh;
  int removed = 0;
};

/// Every vertex of valence 3 of a closed, consistently oriented surface removed, repeatedly
/// (a removal lowers its neighbours' valence), the triangle of its neighbours kept in the
/// surface's orientation; unused vertices dropped. A vertex whose neighbours' triangle
/// already exists is kept (the surface would no longer be manifold).
ValenceThreeRemoval removeValenceThreeVertices(const TriangleMesh& mesh);

} // namespace tagmesh
