// The guide-point/contour mapping JSON (--mapping), then a fixed table read under it.
#include "FuzzSupport.h"

#include "tagmesh/landmarks/ExternalContours.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const std::filesystem::path table = [] {
    const auto t = tagmesh::fuzz::scratch() / "table.tsv";
    std::ofstream(t) << "Slice\tContour\tX\tY\tZ\n"
                        "S1\tLV Endo\t1\t2\t3\nS1\tLV Endo\t2\t2\t3\nS1\tLV Endo\t2\t3\t3\n"
                        "S1\tLV Epi\t0\t0\t3\nS1\tLV Epi\t4\t0\t3\nS1\tLV Epi\t4\t4\t3\n";
    return t;
  }();
  const auto p = tagmesh::fuzz::writeInput("mapping.json", data, size);
  tagmesh::fuzz::refusedOrAccepted([&] {
    const tagmesh::ContourColumns c = tagmesh::readContourColumns(p);
    tagmesh::readExternalContours(table, c);
  });
  return 0;
}
