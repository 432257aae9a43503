#include "tagmesh/deformation/TetMeshing.h"

#include "tagmesh/deformation/MeshMeasures.h"
#include "tagmesh/deformation/TetComponents.h"
#include "tagmesh/segmentation/Error.h"

#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/make_mesh_3.h>

#include "CgalSurfaceMesh.h"

#include <Eigen/Geometry>

#include <map>
#include <vector>

namespace tagmesh {
namespace {

using K = cgal::Kernel;
using Surface = cgal::SurfaceMesh;
using Domain = CGAL::Polyhedral_mesh_domain_with_features_3<K, Surface>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;

} // namespace

TetMesh tetrahedralize(const TriangleMesh& surface, const TetMeshOptions& o)
{
  if (!(o.cellSize > 0) || !(o.facetSize > 0) || !(o.facetDistance > 0) || !(o.radiusEdgeRatio >= 2) ||
      !(o.facetAngle > 0 && o.facetAngle <= 30))
    throw Error("tet meshing: sizes must be positive, radius-edge ratio at least 2, facet angle in (0, 30]");
  const MeshTopology topo = meshTopology(surface);
  if (!topo.closedManifold())
    throw Error("tet meshing: the surface is not a closed manifold (" + std::to_string(topo.boundaryEdges) +
                " boundary, " + std::to_string(topo.nonManifoldEdges) + " non-manifold edges)");
  const Surface sm = cgal::toSurfaceMesh(surface, "tet meshing");
  Domain domain(sm);
  domain.detect_features(o.featureAngle);
  namespace p = CGAL::parameters;
  const Criteria criteria(p::edge_size = o.facetSize, p::facet_angle = o.facetAngle, p::facet_size = o.facetSize,
                          p::facet_distance = o.facetDistance, p::cell_radius_edge_ratio = o.radiusEdgeRatio,
                          p::cell_size = o.cellSize);
  // Perturbation and exudation against slivers, aiming at dihedral angles of 12 degrees and more.
  // No time limit (0): a limit would stop them at a point that depends on the machine's speed
  // and load, and the same input would give another mesh.
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, p::perturb(p::time_limit = 0, p::sliver_bound = 12),
                                            p::exude(p::time_limit = 0, p::sliver_bound = 12));

  TetMesh out;
  std::map<Tr::Vertex_handle, int> index;
  std::vector<Eigen::Vector3d> nodes;
  std::vector<Eigen::Vector4i> tets;
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    Eigen::Vector4i t;
    for (int k = 0; k < 4; ++k) {
      const auto vh = c->vertex(k);
      auto it = index.find(vh);
      if (it == index.end()) {
        const auto& pt = vh->point().point();
        it = index.emplace(vh, static_cast<int>(nodes.size())).first;
        nodes.emplace_back(CGAL::to_double(pt.x()), CGAL::to_double(pt.y()), CGAL::to_double(pt.z()));
      }
      t[k] = it->second;
    }
    const double vol = (nodes[t[1]] - nodes[t[0]]).dot((nodes[t[2]] - nodes[t[0]]).cross(nodes[t[3]] - nodes[t[0]]));
    if (vol < 0)
      std::swap(t[2], t[3]);
    tets.push_back(t);
  }
  if (tets.empty())
    throw Error("tet meshing: no tetrahedra (is the surface oriented and closed?)");
  out.V.resize(static_cast<Eigen::Index>(nodes.size()), 3);
  for (std::size_t i = 0; i < nodes.size(); ++i)
    out.V.row(static_cast<Eigen::Index>(i)) = nodes[i].transpose();
  out.T.resize(static_cast<Eigen::Index>(tets.size()), 4);
  for (std::size_t i = 0; i < tets.size(); ++i)
    out.T.row(static_cast<Eigen::Index>(i)) = tets[i].transpose();
  return largestTetComponent(out); // stray tetrahedra apart from the body are no part of it
}

} // namespace tagmesh
