// The FEM writers' round trip: bytes -> a small tetrahedral mesh -> .vtu and .feb -> read back
// (.vtu with VTK, .feb with expat); nodes and elements must come back as written.
#include "FuzzSupport.h"

#include "tagmesh/deformation/FemExport.h"

#include <expat.h>

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace {

struct FebCounts {
  int nodes = 0, elements = 0, facets = 0;
};

void XMLCALL onStart(void* user, const XML_Char* name, const XML_Char**)
{
  auto* c = static_cast<FebCounts*>(user);
  c->nodes += !std::strcmp(name, "node");
  c->elements += !std::strcmp(name, "elem");
  c->facets += !std::strcmp(name, "tri3");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 2)
    return 0;
  // Nodes from bytes (small integers and halves, so that coordinates print exactly), tets from
  // the following bytes as node indices.
  const int n = 4 + data[0] % 12;
  tagmesh::TetMesh m;
  m.V.resize(n, 3);
  std::size_t at = 1;
  auto next = [&]() -> int { return at < size ? data[at++] : 0; };
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
      m.V(i, k) = (static_cast<int>(next()) - 128) * 0.5;
  const int t = 1 + next() % 8;
  m.T.resize(t, 4);
  for (int e = 0; e < t; ++e)
    for (int k = 0; k < 4; ++k)
      m.T(e, k) = next() % n;
  const auto vtu = tagmesh::fuzz::scratch() / "m.vtu", feb = tagmesh::fuzz::scratch() / "m.feb";
  tagmesh::fuzz::refusedOrAccepted([&] {
    tagmesh::writeTetMeshVtu(m, vtu);
    tagmesh::writeFebio(m, {{"outer", tagmesh::boundaryFaces(m)}}, feb);
    const tagmesh::TetMesh back = tagmesh::readTetMeshVtu(vtu);
    if (back.V.rows() != m.V.rows() || back.T.rows() != m.T.rows() || (back.V - m.V).cwiseAbs().maxCoeff() > 0)
      std::abort(); // the .vtu did not give back what was written
    FebCounts c;
    XML_Parser x = XML_ParserCreate(nullptr);
    XML_SetUserData(x, &c);
    XML_SetStartElementHandler(x, onStart);
    std::ifstream in(feb, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    const bool ok = XML_Parse(x, text.data(), static_cast<int>(text.size()), 1) == XML_STATUS_OK;
    XML_ParserFree(x);
    if (!ok || c.nodes != n || c.elements != t)
      std::abort(); // the .feb is not well-formed or lost nodes or elements
  });
  return 0;
}
