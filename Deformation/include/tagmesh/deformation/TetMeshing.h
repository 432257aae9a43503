#pragma once
// Tetrahedra from a closed surface with CGAL's 3D mesh generator (Mesh_3, polyhedral domain
// with its sharp edges kept as features), and the quality figures FEM users check. CGAL
// stays inside TetMeshing.cxx.
#include "tagmesh/deformation/TetMesh.h"
#include "tagmesh/deformation/TriangleMesh.h"

namespace tagmesh {

struct TetMeshOptions {
  double cellSize = 3.0;          ///< mm, upper bound of the tetrahedra's circumradius
  double facetSize = 3.0;         ///< mm, of the boundary triangles
  double facetDistance = 0.3;     ///< mm, boundary triangles to the input surface
  double facetAngle = 25;         ///< degrees, lower bound of boundary triangle angles
  double radiusEdgeRatio = 3.0;   ///< upper bound of circumradius / shortest edge
  double featureAngle = 60;       ///< sharper surface edges are kept as features
};

/// Throws Error naming the problem when the surface is not a closed manifold or meshing
/// gives no tetrahedra.
TetMesh tetrahedralize(const TriangleMesh& surface, const TetMeshOptions& options = {});

struct TetQuality {
  double minDihedralDeg = 0, maxDihedralDeg = 0;
  double maxRadiusEdgeRatio = 0, meanRadiusEdgeRatio = 0;
  int inverted = 0;   ///< tetrahedra of non-positive volume
  double volume = 0;  ///< mm^3
};

/// Dihedral angles, circumradius / shortest edge, orientation and volume of every tetrahedron.
TetQuality tetQuality(const TetMesh& mesh);

} // namespace tagmesh
