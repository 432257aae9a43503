#include "tagmesh/deformation/SurfaceFolds.h"

#include "tagmesh/deformation/TriangleQuality.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"

#include "CgalSurfaceMesh.h"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <Eigen/Geometry>

#include <iterator>
#include <set>
#include <utility>
#include <vector>

namespace tagmesh {
namespace {

using Mesh = cgal::SurfaceMesh;

Eigen::Vector3d normal(const TriangleMesh& m, Eigen::Index f)
{
  const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
  return (b - a).cross(c - a);
}

std::set<int> selfIntersectingTriangles(const TriangleMesh& m)
{
  const Mesh cg = cgal::toSurfaceMesh(m, "fold check");
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(faces(cg), cg, std::back_inserter(pairs));
  std::set<int> crossing; // toSurfaceMesh adds the faces in order: face i is triangle i
  for (const auto& [a, b] : pairs) {
    crossing.insert(static_cast<int>(a.idx()));
    crossing.insert(static_cast<int>(b.idx()));
  }
  return crossing;
}

} // namespace

std::string SurfaceFolds::problem() const
{
  std::string out;
  auto add = [&](int n, const std::string& what) {
    if (n > 0)
      out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + what;
  };
  add(selfIntersecting, "self-intersecting triangles");
  add(flipped, "flipped triangles");
  if (slivers > 0)
    out += (out.empty() ? "" : ", ") + std::to_string(slivers) + " triangles of radius ratio below " +
           formatNumber(floor, 2) + " (min " + formatNumber(minRadiusRatio, 4) + ")";
  return out;
}

SurfaceFolds surfaceFolds(const TriangleMesh& mesh, const TriangleMesh* reference, double floor)
{
  SurfaceFolds out;
  out.floor = floor;
  if (mesh.F.rows() == 0)
    return out;
  const Eigen::VectorXd q = radiusRatios(mesh);
  out.minRadiusRatio = q.minCoeff();
  std::set<int> unsound = selfIntersectingTriangles(mesh);
  out.selfIntersecting = static_cast<int>(unsound.size());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    if (q[f] < floor) {
      ++out.slivers;
      unsound.insert(static_cast<int>(f));
    }
  if (reference && reference->F.rows() == mesh.F.rows())
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
      if (normal(mesh, f).dot(normal(*reference, f)) < 0) {
        ++out.flipped;
        unsound.insert(static_cast<int>(f));
      }
  out.unsound.assign(unsound.begin(), unsound.end());
  return out;
}

} // namespace tagmesh
