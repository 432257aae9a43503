#pragma once
// Uniform linear subdivision: every triangle split into k x k, new vertices on the edges and
// inside shared between neighbours (the surface is unchanged; V grows about k^2 times).
// Used to scale the benchmarks from the 2833-vertex model to 10k, 100k and 1M vertices.
#include "tagmesh/deformation/TriangleMesh.h"

#include <map>
#include <vector>

namespace tagmesh::test {

inline TriangleMesh subdivide(const TriangleMesh& m, int k)
{
  if (k <= 1)
    return m;
  std::vector<Eigen::RowVector3d> V;
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    V.push_back(m.V.row(i));
  std::map<std::pair<int, int>, std::vector<int>> edgePoints; // (a<b) -> k-1 points from a to b
  auto edge = [&](int a, int b) {
    const bool flip = a > b;
    const auto key = flip ? std::make_pair(b, a) : std::make_pair(a, b);
    auto it = edgePoints.find(key);
    if (it == edgePoints.end()) {
      std::vector<int> pts;
      for (int s = 1; s < k; ++s) {
        V.push_back(m.V.row(key.first) + (m.V.row(key.second) - m.V.row(key.first)) * (static_cast<double>(s) / k));
        pts.push_back(static_cast<int>(V.size()) - 1);
      }
      it = edgePoints.emplace(key, pts).first;
    }
    std::vector<int> pts = it->second;
    if (flip)
      std::reverse(pts.begin(), pts.end());
    return pts;
  };
  std::vector<Eigen::RowVector3i> F;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const int a = m.F(f, 0), b = m.F(f, 1), c = m.F(f, 2);
    const auto ab = edge(a, b), ac = edge(a, c), bc = edge(b, c);
    // Grid index (i, j): point a + i/k (b - a) + j/k (c - a), i + j <= k.
    std::vector<std::vector<int>> id(k + 1, std::vector<int>(k + 1, -1));
    id[0][0] = a;
    id[k][0] = b;
    id[0][k] = c;
    for (int s = 1; s < k; ++s) {
      id[s][0] = ab[s - 1];
      id[0][s] = ac[s - 1];
      id[k - s][s] = bc[s - 1];
    }
    for (int i = 1; i < k; ++i)
      for (int j = 1; i + j < k; ++j) {
        V.push_back(m.V.row(a) + (m.V.row(b) - m.V.row(a)) * (static_cast<double>(i) / k) +
                    (m.V.row(c) - m.V.row(a)) * (static_cast<double>(j) / k));
        id[i][j] = static_cast<int>(V.size()) - 1;
      }
    for (int i = 0; i < k; ++i)
      for (int j = 0; i + j < k; ++j) {
        F.emplace_back(id[i][j], id[i + 1][j], id[i][j + 1]);
        if (i + j + 1 < k)
          F.emplace_back(id[i + 1][j], id[i + 1][j + 1], id[i][j + 1]);
      }
  }
  TriangleMesh out;
  out.V.resize(V.size(), 3);
  for (std::size_t i = 0; i < V.size(); ++i)
    out.V.row(i) = V[i];
  out.F.resize(F.size(), 3);
  for (std::size_t i = 0; i < F.size(); ++i)
    out.F.row(i) = F[i];
  return out;
}

} // namespace tagmesh::test
