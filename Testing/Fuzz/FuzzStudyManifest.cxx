// The study manifest (study.json): any bytes are read or refused with an Error.
#include "FuzzSupport.h"

#include "tagmesh/segmentation/StudyManifest.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const auto p = tagmesh::fuzz::writeInput("study.json", data, size);
  tagmesh::fuzz::refusedOrAccepted([&] { tagmesh::readStudyManifest(p); });
  return 0;
}
