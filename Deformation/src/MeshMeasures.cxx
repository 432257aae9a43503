#include "tagmesh/deformation/MeshMeasures.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <map>
#include <numeric>
#include <vector>

namespace tagmesh {

double enclosedVolume(const TriangleMesh& m)
{
  double v = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    v += a.dot(b.cross(c));
  }
  return v / 6.0;
}

double surfaceArea(const TriangleMesh& m)
{
  double s = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    s += 0.5 * (b - a).cross(c - a).norm();
  }
  return s;
}

double meanEdgeLength(const TriangleMesh& m)
{
  double s = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int j = 0; j < 3; ++j)
      s += (m.V.row(m.F(f, j)) - m.V.row(m.F(f, (j + 1) % 3))).norm();
  return m.F.rows() > 0 ? s / (3.0 * static_cast<double>(m.F.rows())) : 0.0;
}

MeshTopology meshTopology(const TriangleMesh& m)
{
  MeshTopology t;
  // Undirected edge -> (count, sum of directions: +1 for a->b with a<b, -1 otherwise).
  std::map<std::pair<int, int>, std::pair<int, int>> edges;
  std::vector<int> parent(m.V.rows());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&parent](int x) {
    while (parent[x] != x)
      x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<char> used(m.V.rows(), 0);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      used[a] = 1;
      auto& e = edges[{std::min(a, b), std::max(a, b)}];
      e.first += 1;
      e.second += a < b ? 1 : -1;
      parent[find(a)] = find(b);
    }
  for (const auto& [key, e] : edges) {
    if (e.first == 1)
      ++t.boundaryEdges;
    else if (e.first > 2)
      ++t.nonManifoldEdges;
    else if (e.second != 0)
      ++t.inconsistentEdges;
  }
  int nv = 0;
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    if (used[i]) {
      ++nv;
      if (find(static_cast<int>(i)) == static_cast<int>(i))
        ++t.components;
    }
  t.eulerCharacteristic = nv - static_cast<int>(edges.size()) + static_cast<int>(m.F.rows());
  return t;
}

} // namespace tagmesh
