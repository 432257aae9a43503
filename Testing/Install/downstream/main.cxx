// A downstream user of TagMesh::Deformation: a unit cube round-trips through a .vtp file
// and keeps its volume (1) and topology (closed, one component, Euler characteristic 2).
#include <tagmesh/deformation/MeshIO.h>
#include <tagmesh/deformation/MeshMeasures.h>

#include <cmath>
#include <iostream>

int main(int argc, char** argv)
{
  if (argc != 2)
    return 2;
  tagmesh::TriangleMesh cube;
  cube.V.resize(8, 3);
  for (int i = 0; i < 8; ++i)
    cube.V.row(i) << (i & 1), (i >> 1) & 1, (i >> 2) & 1;
  cube.F.resize(12, 3);
  cube.F << 0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5;
  tagmesh::writeTriangleMesh(cube, argv[1]);
  const tagmesh::TriangleMesh back = tagmesh::readTriangleMesh(argv[1]);
  const double v = tagmesh::enclosedVolume(back);
  const auto topo = tagmesh::meshTopology(back);
  std::cout << "downstream: volume " << v << ", closed " << topo.closedManifold() << ", euler "
            << topo.eulerCharacteristic << "\n";
  return std::abs(v - 1.0) < 1e-12 && topo.closedManifold() && topo.eulerCharacteristic == 2 ? 0 : 1;
}
