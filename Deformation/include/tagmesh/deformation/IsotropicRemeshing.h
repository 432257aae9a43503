#pragma once
// Isotropic remeshing (CGAL Polygon Mesh Processing): near-equilateral triangles of one edge
// length over a closed surface, so that a surface from marching cubes becomes a model with
// good radius-ratio quality. Sharp creases (e.g. the rim of a flat base) are kept as
// constrained edges. CGAL stays inside IsotropicRemeshing.cxx.
#include "tagmesh/deformation/TriangleMesh.h"

namespace tagmesh {

struct RemeshOptions {
  int targetVertices = 2800;
  int iterations = 5;
  double featureAngleDeg = 80; ///< dihedral angle above which an edge is a crease to keep
};

/// The edge length is chosen from the area for about `targetVertices` vertices, then
/// corrected (up to three more passes) until within 3 % of it. Throws Error for an empty mesh or a target under 50 vertices.
TriangleMesh isotropicRemesh(const TriangleMesh& mesh, const RemeshOptions& options = {});

} // namespace tagmesh
