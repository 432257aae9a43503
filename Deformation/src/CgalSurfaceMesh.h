#pragma once
// Private to the Deformation module: a TriangleMesh as CGAL's Surface_mesh (exact predicates,
// inexact constructions), for the CGAL steps (remeshing, the fold check, tet meshing).
#include "tagmesh/deformation/TriangleMesh.h"
#include "tagmesh/segmentation/Error.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <string>
#include <vector>

namespace tagmesh::cgal {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

/// Throws Error("<what>: triangle N makes the surface non-manifold") when CGAL refuses a face.
inline SurfaceMesh toSurfaceMesh(const TriangleMesh& m, const std::string& what)
{
  SurfaceMesh out;
  std::vector<SurfaceMesh::Vertex_index> v;
  v.reserve(static_cast<std::size_t>(m.V.rows()));
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    v.push_back(out.add_vertex(Kernel::Point_3(m.V(i, 0), m.V(i, 1), m.V(i, 2))));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (out.add_face(v[m.F(f, 0)], v[m.F(f, 1)], v[m.F(f, 2)]) == SurfaceMesh::null_face())
      throw Error(what + ": triangle " + std::to_string(f) + " makes the surface non-manifold");
  return out;
}

} // namespace tagmesh::cgal
