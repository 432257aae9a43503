#pragma once
// Measures of a triangle mesh: enclosed volume, area, and the topology checks that tell a
// closed, manifold surface (the kind the deformation and the tet mesher need).
#include "tagmesh/deformation/TriangleMesh.h"

namespace tagmesh {

/// Signed volume enclosed by a closed, consistently oriented mesh (divergence theorem);
/// positive when the triangles face outwards. mm^3.
double enclosedVolume(const TriangleMesh& mesh);
double surfaceArea(const TriangleMesh& mesh);
/// Mean length of the triangles' edges (each edge once per triangle: on a closed surface, the
/// mean over the edges). 0 for a mesh without triangles.
double meanEdgeLength(const TriangleMesh& mesh);

struct MeshTopology {
  int boundaryEdges = 0;     ///< edges with one triangle
  int nonManifoldEdges = 0;  ///< edges with more than two triangles
  int inconsistentEdges = 0; ///< interior edges whose two triangles disagree on orientation
  int components = 0;        ///< connected components (by shared edges)
  int eulerCharacteristic = 0; ///< V - E + F over referenced vertices
  bool closedManifold() const { return boundaryEdges == 0 && nonManifoldEdges == 0 && inconsistentEdges == 0; }
};

MeshTopology meshTopology(const TriangleMesh& mesh);

} // namespace tagmesh
