#pragma once
// What makes a mesh unusable as a closed surface (the generic LV model, a surface to mesh
// into tetrahedra), in words a user can act on, and the standard repairs.
#include "tagmesh/deformation/TriangleMesh.h"

#include <string>
#include <vector>

namespace tagmesh {

/// The first problem found, or "" for a closed, consistently outward-oriented, manifold,
/// single-component surface without duplicate vertices or zero-area triangles. In order:
/// vertex indices out of range, zero-area triangles, duplicate vertices, non-manifold edges,
/// boundary edges (holes), inconsistent orientation, several components, inward orientation.
std::string closedSurfaceProblem(const TriangleMesh& mesh);

/// Throws Error("<what>: <problem>", plus how to repair it when `tagmesh repair-mesh` can).
void requireClosedSurface(const TriangleMesh& mesh, const std::string& what);

struct RepairOptions {
  bool largestComponent = false; ///< drop every component but the one with the most triangles
};

struct SurfaceRepair {
  TriangleMesh mesh;
  std::vector<std::string> actions; ///< what was done, one line each
};

/// The standard repairs: merge coincident vertices, drop zero-area and repeated triangles,
/// drop unused vertices, orient every component consistently and outwards (when closed),
/// optionally keep the largest component. Holes and non-manifold edges are reported by
/// closedSurfaceProblem(), not repaired.
SurfaceRepair repairSurface(const TriangleMesh& mesh, const RepairOptions& options = {});

} // namespace tagmesh
