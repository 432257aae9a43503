#pragma once
// Structured triangulations of the generic shell (the phantom's true surface) and of its
// cavity, in the generic model frame; map the vertices to get any frame's true surface.
#include "tagmesh/deformation/TriangleMesh.h"
#include "tagmesh/phantom/LVShape.h"

#include <vector>

namespace tagmesh::phantom {

enum class SurfaceRegion { Endo = 1, Epi = 2, Base = 3 };

struct ShellMesh {
  TriangleMesh mesh;        ///< closed, outward oriented (endo faces point into the cavity)
  std::vector<int> region;  ///< per vertex: SurfaceRegion (base-rim vertices count as endo/epi)
};

/// nPhi points around, nRings rings from apex to base on each wall, nBase rings across the base.
ShellMesh makeShellMesh(const LVShape& shape, int nPhi = 72, int nRings = 30, int nBase = 3);
/// The cavity: the endocardium closed by the base disc, outward oriented.
TriangleMesh makeCavityMesh(const LVShape& shape, int nPhi = 72, int nRings = 30);

} // namespace tagmesh::phantom
