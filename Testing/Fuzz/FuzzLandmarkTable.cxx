// landmarks.csv: read, then embedded on a small closed model (ids, triangles, barycentrics).
#include "FuzzSupport.h"

#include "tagmesh/deformation/LandmarkEmbedding.h"
#include "tagmesh/segmentation/LandmarkTable.h"
#include "tagmesh/test/Shapes.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const tagmesh::TriangleMesh model = tagmesh::test::icosphere(2, 30.0);
  const auto p = tagmesh::fuzz::writeInput("landmarks.csv", data, size);
  tagmesh::fuzz::refusedOrAccepted([&] {
    const auto pairs = tagmesh::readLandmarks(p);
    tagmesh::embedLandmarks(pairs, model, p.string(), 1e9);
  });
  return 0;
}
