#include "tagmesh/deformation/IsotropicRemeshing.h"

#include "tagmesh/segmentation/Error.h"

#include "CgalSurfaceMesh.h"

#include <Eigen/Geometry>

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>

#include <cmath>
#include <vector>

namespace tagmesh {
namespace {

using Mesh = cgal::SurfaceMesh;
namespace PMP = CGAL::Polygon_mesh_processing;

TriangleMesh fromCgal(const Mesh& m)
{
  TriangleMesh out;
  out.V.resize(static_cast<Eigen::Index>(m.number_of_vertices()), 3);
  std::vector<int> index(m.num_vertices(), -1);
  int k = 0;
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    out.V.row(k) << p.x(), p.y(), p.z();
    index[v.idx()] = k++;
  }
  out.F.resize(static_cast<Eigen::Index>(m.number_of_faces()), 3);
  int f = 0;
  for (auto face : m.faces()) {
    int c = 0;
    for (auto v : m.vertices_around_face(m.halfedge(face)))
      out.F(f, c++) = index[v.idx()];
    ++f;
  }
  return out;
}

void remesh(Mesh& m, double edge, const RemeshOptions& o)
{
  auto creases = m.add_property_map<Mesh::Edge_index, bool>("e:crease", false).first;
  PMP::detect_sharp_edges(m, o.featureAngleDeg, creases);
  PMP::isotropic_remeshing(faces(m), edge, m,
                           CGAL::parameters::number_of_iterations(o.iterations)
                               .edge_is_constrained_map(creases)
                               .protect_constraints(false)
                               .relax_constraints(false));
  m.collect_garbage();
}

} // namespace

TriangleMesh isotropicRemesh(const TriangleMesh& mesh, const RemeshOptions& o)
{
  if (mesh.V.rows() < 4 || mesh.F.rows() < 4)
    throw Error("remeshing: the mesh is empty");
  if (o.targetVertices < 50 || o.iterations < 1)
    throw Error("remeshing: target vertex count must be at least 50, found " + std::to_string(o.targetVertices));
  double area = 0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    area += 0.5 * (mesh.V.row(mesh.F(f, 1)) - mesh.V.row(mesh.F(f, 0)))
                      .cross(mesh.V.row(mesh.F(f, 2)) - mesh.V.row(mesh.F(f, 0)))
                      .norm();
  // A closed surface of V vertices has about 2V triangles; equilateral of edge e: area sqrt(3)/4 e^2.
  double edge = std::sqrt(2.0 * area / (std::sqrt(3.0) * o.targetVertices));
  Mesh m = cgal::toSurfaceMesh(mesh, "remeshing");
  remesh(m, edge, o);
  // Correct the edge length for the count reached and remesh the result again (cheap now),
  // until within 3 % of the target (at most three corrections).
  for (int pass = 0; pass < 3; ++pass) {
    const double ratio = static_cast<double>(m.number_of_vertices()) / o.targetVertices;
    if (pass > 0 && std::abs(ratio - 1) < 0.03)
      break;
    edge *= std::sqrt(ratio);
    remesh(m, edge, o);
  }
  return fromCgal(m);
}

} // namespace tagmesh
