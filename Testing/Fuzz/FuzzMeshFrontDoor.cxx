// The mesh-loading front door: our checks, then VTK's readers, then the surface validation,
// for every format (the first byte picks the extension).
#include "FuzzSupport.h"

#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/SurfaceValidation.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 1)
    return 0;
  static const char* ext[] = {".vtp", ".vtk", ".stl", ".obj", ".ply"};
  const auto p = tagmesh::fuzz::writeInput(std::string("mesh") + ext[data[0] % 5], data + 1, size - 1);
  tagmesh::fuzz::refusedOrAccepted([&] {
    const tagmesh::TriangleMesh m = tagmesh::readTriangleMesh(p);
    tagmesh::closedSurfaceProblem(m);
    tagmesh::repairSurface(m);
  });
  return 0;
}
