// contours.csv: TagMesh's own reader and the foreign-table reader with default columns.
#include "FuzzSupport.h"

#include "tagmesh/landmarks/ExternalContours.h"
#include "tagmesh/landmarks/SliceContours.h"
#include "tagmesh/segmentation/ContourTable.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const auto p = tagmesh::fuzz::writeInput("contours.csv", data, size);
  tagmesh::fuzz::refusedOrAccepted([&] {
    const auto points = tagmesh::readContours(p);
    tagmesh::groupSliceContours(points, 0); // the slices of frame 0: counts, planes, indices
  });
  tagmesh::fuzz::refusedOrAccepted([&] { tagmesh::readExternalContours(p); });
  return 0;
}
