#include "tagmesh/deformation/ValenceThreeRemoval.h"

#include <algorithm>
#include <array>
#include <set>
#include <vector>

namespace tagmesh {

namespace {

std::array<int, 3> sortedFace(int a, int b, int c)
{
  std::array<int, 3> f{a, b, c};
  std::sort(f.begin(), f.end());
  return f;
}

} // namespace

ValenceThreeRemoval removeValenceThreeVertices(const TriangleMesh& mesh)
{
  std::vector<std::array<int, 3>> faces(static_cast<std::size_t>(mesh.F.rows()));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    faces[f] = {mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)};
  std::vector<char> alive(faces.size(), 1);
  int removed = 0;
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<std::vector<int>> around(static_cast<std::size_t>(mesh.V.rows()));
    std::set<std::array<int, 3>> present;
    for (std::size_t f = 0; f < faces.size(); ++f)
      if (alive[f]) {
        for (int v : faces[f])
          around[v].push_back(static_cast<int>(f));
        present.insert(sortedFace(faces[f][0], faces[f][1], faces[f][2]));
      }
    std::vector<char> touched(around.size(), 0);
    for (std::size_t v = 0; v < around.size(); ++v) {
      if (around[v].size() != 3 || touched[v])
        continue;
      // Each face rotated to start at v: (v, x, y); on a closed oriented surface the three
      // fan around v as (v,a,b), (v,b,c), (v,c,a).
      std::array<std::array<int, 2>, 3> fan;
      bool neighbourTouched = false;
      for (int k = 0; k < 3; ++k) {
        const std::array<int, 3>& f = faces[around[v][k]];
        const int at = static_cast<int>(std::find(f.begin(), f.end(), static_cast<int>(v)) - f.begin());
        fan[k] = {f[(at + 1) % 3], f[(at + 2) % 3]};
        neighbourTouched = neighbourTouched || touched[fan[k][0]] || touched[fan[k][1]];
      }
      if (neighbourTouched)
        continue;
      const int a = fan[0][0], b = fan[0][1];
      int c = -1;
      for (int k = 1; k < 3; ++k)
        if (fan[k][0] == b)
          c = fan[k][1];
      if (c < 0 || c == a || present.count(sortedFace(a, b, c)))
        continue;
      for (int f : around[v])
        alive[f] = 0;
      faces.push_back({a, b, c});
      alive.push_back(1);
      present.insert(sortedFace(a, b, c));
      touched[v] = touched[a] = touched[b] = touched[c] = 1;
      ++removed;
      changed = true;
    }
  }
  // Compact: keep the used vertices in their order.
  std::vector<char> inUse(static_cast<std::size_t>(mesh.V.rows()), 0);
  int kept = 0;
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (alive[f]) {
      ++kept;
      for (int v : faces[f])
        inUse[v] = 1;
    }
  std::vector<int> index(inUse.size(), -1);
  int used = 0;
  for (std::size_t v = 0; v < inUse.size(); ++v)
    if (inUse[v])
      index[v] = used++;
  ValenceThreeRemoval out;
  out.removed = removed;
  out.mesh.V.resize(used, 3);
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    if (index[v] >= 0)
      out.mesh.V.row(index[v]) = mesh.V.row(v);
  out.mesh.F.resize(kept, 3);
  int row = 0;
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (alive[f])
      out.mesh.F.row(row++) << index[faces[f][0]], index[faces[f][1]], index[faces[f][2]];
  return out;
}

} // namespace tagmesh
