#pragma once
// Which vertices of a mesh the camera sees: a software depth buffer at the window's
// resolution (no graphics context, so it runs headless and gives the same answer everywhere).
#include "tagmesh/deformation/TriangleMesh.h"
#include "tagmesh/deformation/ViewCamera.h"

#include <vector>

namespace tagmesh {

/// True for a vertex inside the view whose depth is within `tolerancePixels` pixel footprints
/// (the size of one pixel at the vertex's depth) of the nearest triangle drawn at its pixel.
/// `projection` is projectToTexture(mesh.V, camera).
std::vector<bool> visibleVertices(const TriangleMesh& mesh, const ViewCamera& camera,
                                  const TextureProjection& projection, double tolerancePixels = 2.0);

} // namespace tagmesh
