#include "tagmesh/deformation/SurfaceValidation.h"

#include "tagmesh/deformation/MeshMeasures.h"
#include "tagmesh/segmentation/Error.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <map>
#include <numeric>
#include <queue>
#include <set>
#include <tuple>

namespace tagmesh {
namespace {

double scaleOf(const TriangleMesh& m)
{
  return m.V.rows() ? (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm() : 0.0;
}

bool zeroArea(const TriangleMesh& m, Eigen::Index f, double scale)
{
  const int a = m.F(f, 0), b = m.F(f, 1), c = m.F(f, 2);
  if (a == b || b == c || a == c)
    return true;
  const Eigen::Vector3d p = m.V.row(a), q = m.V.row(b), r = m.V.row(c);
  return (q - p).cross(r - p).norm() <= 1e-12 * scale * scale;
}

// Vertex -> representative of its position (exact coordinates).
std::vector<int> coincident(const TriangleMesh& m)
{
  std::map<std::tuple<double, double, double>, int> first;
  std::vector<int> rep(m.V.rows());
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    rep[i] = first.emplace(std::make_tuple(m.V(i, 0), m.V(i, 1), m.V(i, 2)), static_cast<int>(i)).first->second;
  return rep;
}

// Orients the triangles of each edge-connected component consistently (breadth first from its
// first triangle); false when a component cannot be (a non-orientable or non-manifold one).
bool orientConsistently(TriangleMesh& m, std::vector<int>& component)
{
  std::map<std::pair<int, int>, std::vector<int>> edgeFaces;
  for (int f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      edgeFaces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  component.assign(m.F.rows(), -1);
  bool ok = true;
  int next = 0;
  for (int seed = 0; seed < m.F.rows(); ++seed) {
    if (component[seed] >= 0)
      continue;
    std::queue<int> q;
    q.push(seed);
    component[seed] = next;
    while (!q.empty()) {
      const int f = q.front();
      q.pop();
      for (int k = 0; k < 3; ++k) {
        const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
        const auto& faces = edgeFaces[{std::min(a, b), std::max(a, b)}];
        if (faces.size() != 2)
          continue;
        const int g = faces[0] == f ? faces[1] : faces[0];
        // g agrees with f when it runs the shared edge b -> a.
        bool agrees = false;
        for (int j = 0; j < 3; ++j)
          agrees = agrees || (m.F(g, j) == b && m.F(g, (j + 1) % 3) == a);
        if (component[g] < 0) {
          if (!agrees)
            std::swap(m.F(g, 1), m.F(g, 2));
          component[g] = next;
          q.push(g);
        } else if (!agrees) {
          ok = false;
        }
      }
    }
    ++next;
  }
  return ok;
}

} // namespace

std::string closedSurfaceProblem(const TriangleMesh& m)
{
  if (m.V.rows() == 0 || m.F.rows() == 0)
    return "the mesh is empty";
  if (!m.V.allFinite())
    return "the mesh has non-finite vertex coordinates";
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (m.F(f, k) < 0 || m.F(f, k) >= m.V.rows())
        return "triangle " + std::to_string(f) + " refers to vertex " + std::to_string(m.F(f, k)) + " of " +
               std::to_string(m.V.rows());
  const double scale = scaleOf(m);
  int degenerate = 0, firstDegenerate = -1;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (zeroArea(m, f, scale) && degenerate++ == 0)
      firstDegenerate = static_cast<int>(f);
  if (degenerate)
    return std::to_string(degenerate) + " triangle(s) with zero area (degenerate), the first is triangle " +
           std::to_string(firstDegenerate);
  const std::vector<int> rep = coincident(m);
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    if (rep[i] != i)
      return "duplicate vertices: vertices " + std::to_string(rep[i]) + " and " + std::to_string(i) +
             " coincide (the surface is not joined there)";
  const MeshTopology t = meshTopology(m);
  if (t.nonManifoldEdges)
    return std::to_string(t.nonManifoldEdges) + " non-manifold edge(s) (shared by more than two triangles)";
  if (t.boundaryEdges)
    return std::to_string(t.boundaryEdges) + " boundary edges: the surface has holes, it must be closed";
  if (t.inconsistentEdges)
    return std::to_string(t.inconsistentEdges) +
           " edge(s) where neighbouring triangles disagree on orientation (inconsistent winding)";
  if (t.components != 1)
    return std::to_string(t.components) + " components where one closed surface is expected";
  if (enclosedVolume(m) < 0)
    return "the triangles face inwards (negative enclosed volume)";
  return "";
}

void requireClosedSurface(const TriangleMesh& m, const std::string& what)
{
  const std::string p = closedSurfaceProblem(m);
  if (p.empty())
    return;
  const bool repairable = p.find("duplicate") != std::string::npos || p.find("zero area") != std::string::npos ||
                          p.find("orientation") != std::string::npos || p.find("inwards") != std::string::npos ||
                          p.find("components") != std::string::npos;
  throw Error(what + ": " + p +
              (repairable ? "; repair it with: tagmesh repair-mesh IN -o OUT" +
                                std::string(p.find("components") != std::string::npos ? " --largest-component" : "")
                          : ""));
}

SurfaceRepair repairSurface(const TriangleMesh& in, const RepairOptions& o)
{
  if (in.V.rows() == 0 || in.F.rows() == 0)
    throw Error("repair: the mesh is empty");
  if (!in.V.allFinite())
    throw Error("repair: the mesh has non-finite vertex coordinates (no standard repair)");
  SurfaceRepair r;
  TriangleMesh m = in;
  // Coincident vertices become one.
  const std::vector<int> rep = coincident(m);
  int merged = 0;
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    merged += rep[i] != i;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      m.F(f, k) = rep[m.F(f, k)];
  if (merged)
    r.actions.push_back("merged " + std::to_string(merged) + " duplicate vertices");
  // Zero-area and repeated triangles go.
  const double scale = scaleOf(m);
  std::set<std::array<int, 3>> seen;
  std::vector<Eigen::Index> keep;
  int dropped = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    std::array<int, 3> key{m.F(f, 0), m.F(f, 1), m.F(f, 2)};
    std::sort(key.begin(), key.end());
    if (zeroArea(m, f, scale) || !seen.insert(key).second) {
      ++dropped;
      continue;
    }
    keep.push_back(f);
  }
  if (dropped)
    r.actions.push_back("dropped " + std::to_string(dropped) + " zero-area or repeated triangles");
  Eigen::MatrixX3i F(keep.size(), 3);
  for (std::size_t k = 0; k < keep.size(); ++k)
    F.row(static_cast<Eigen::Index>(k)) = m.F.row(keep[k]);
  m.F = F;
  // Orientation: consistent within each component, then outwards for the closed ones.
  std::vector<int> component;
  const TriangleMesh before = m;
  const bool consistent = orientConsistently(m, component);
  if (!consistent)
    r.actions.push_back("could not orient every component consistently (non-orientable or non-manifold)");
  int flippedFaces = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    flippedFaces += m.F.row(f) != before.F.row(f);
  const int components = component.empty() ? 0 : *std::max_element(component.begin(), component.end()) + 1;
  for (int c = 0; c < components; ++c) {
    TriangleMesh part;
    part.V = m.V;
    std::vector<Eigen::Index> faces;
    for (Eigen::Index f = 0; f < m.F.rows(); ++f)
      if (component[f] == c)
        faces.push_back(f);
    part.F.resize(faces.size(), 3);
    for (std::size_t k = 0; k < faces.size(); ++k)
      part.F.row(static_cast<Eigen::Index>(k)) = m.F.row(faces[k]);
    if (meshTopology(part).boundaryEdges == 0 && enclosedVolume(part) < 0) {
      for (Eigen::Index f : faces)
        std::swap(m.F(f, 1), m.F(f, 2));
      flippedFaces += static_cast<int>(faces.size());
    }
  }
  if (flippedFaces)
    r.actions.push_back("turned " + std::to_string(flippedFaces) + " triangles to a consistent outward orientation");
  if (o.largestComponent && components > 1) {
    std::vector<int> size(components, 0);
    for (int c : component)
      ++size[c];
    const int best = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
    std::vector<Eigen::Index> faces;
    for (Eigen::Index f = 0; f < m.F.rows(); ++f)
      if (component[f] == best)
        faces.push_back(f);
    Eigen::MatrixX3i G(faces.size(), 3);
    for (std::size_t k = 0; k < faces.size(); ++k)
      G.row(static_cast<Eigen::Index>(k)) = m.F.row(faces[k]);
    m.F = G;
    r.actions.push_back("kept the largest of " + std::to_string(components) + " components (" +
                        std::to_string(faces.size()) + " triangles)");
  }
  // Unused vertices go; indices renumbered.
  std::vector<int> index(m.V.rows(), -1);
  int n = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (index[m.F(f, k)] < 0)
        index[m.F(f, k)] = n++;
  r.mesh.V.resize(n, 3);
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    if (index[i] >= 0)
      r.mesh.V.row(index[i]) = m.V.row(i);
  r.mesh.F.resize(m.F.rows(), 3);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      r.mesh.F(f, k) = index[m.F(f, k)];
  if (n < m.V.rows())
    r.actions.push_back("dropped " + std::to_string(m.V.rows() - n) + " unused vertices");
  return r;
}

} // namespace tagmesh
