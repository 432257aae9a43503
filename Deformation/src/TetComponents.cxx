#include "tagmesh/deformation/TetComponents.h"

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <vector>

namespace tagmesh {

TetMesh largestTetComponent(const TetMesh& mesh, int* dropped)
{
  const int nt = static_cast<int>(mesh.T.rows());
  // Union-find over tetrahedra sharing a face.
  std::vector<int> parent(nt);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) {
    while (parent[i] != i)
      i = parent[i] = parent[parent[i]];
    return i;
  };
  std::map<std::array<int, 3>, int> firstWithFace;
  for (int t = 0; t < nt; ++t)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> f{};
      for (int k = 0, j = 0; k < 4; ++k)
        if (k != skip)
          f[j++] = mesh.T(t, k);
      std::sort(f.begin(), f.end());
      const auto [it, fresh] = firstWithFace.emplace(f, t);
      if (!fresh)
        parent[find(t)] = find(it->second);
    }
  std::vector<int> size(nt, 0);
  for (int t = 0; t < nt; ++t)
    ++size[find(t)];
  const int keep = nt == 0 ? -1 : static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());

  std::vector<int> node(mesh.V.rows(), -1);
  std::vector<int> kept;
  for (int t = 0; t < nt; ++t)
    if (find(t) == keep) {
      kept.push_back(t);
      for (int k = 0; k < 4; ++k)
        node[mesh.T(t, k)] = 0;
    }
  int n = 0;
  for (int& i : node)
    if (i == 0)
      i = n++;
  TetMesh out;
  out.V.resize(n, 3);
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i)
    if (node[i] >= 0)
      out.V.row(node[i]) = mesh.V.row(i);
  out.T.resize(static_cast<Eigen::Index>(kept.size()), 4);
  for (std::size_t r = 0; r < kept.size(); ++r)
    for (int k = 0; k < 4; ++k)
      out.T(static_cast<Eigen::Index>(r), k) = node[mesh.T(kept[r], k)];
  if (dropped)
    *dropped = nt - static_cast<int>(kept.size());
  return out;
}

} // namespace tagmesh
