#include "CgalArap.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_deformation.h>

#include <stdexcept>

namespace tagmesh::bench {

Eigen::MatrixX3d cgalArapDeform(const TriangleMesh& m, const std::vector<int>& controls, const Eigen::MatrixX3d& targets,
                                unsigned iterations)
{
  using Kernel = CGAL::Simple_cartesian<double>;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  using VD = Mesh::Vertex_index;
  Mesh mesh;
  std::vector<VD> vd;
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    vd.push_back(mesh.add_vertex(Kernel::Point_3(m.V(i, 0), m.V(i, 1), m.V(i, 2))));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (mesh.add_face(vd[m.F(f, 0)], vd[m.F(f, 1)], vd[m.F(f, 2)]) == Mesh::null_face())
      throw std::runtime_error("CGAL ARAP: non-manifold input");
  CGAL::Surface_mesh_deformation<Mesh> deform(mesh);
  deform.insert_roi_vertices(mesh.vertices().begin(), mesh.vertices().end());
  for (int c : controls)
    deform.insert_control_vertex(vd[c]);
  if (!deform.preprocess())
    throw std::runtime_error("CGAL ARAP: preprocessing failed");
  for (std::size_t k = 0; k < controls.size(); ++k)
    deform.set_target_position(vd[controls[k]], Kernel::Point_3(targets(k, 0), targets(k, 1), targets(k, 2)));
  deform.deform(iterations, 0.0);
  Eigen::MatrixX3d out(m.V.rows(), 3);
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
    const auto& p = mesh.point(vd[i]);
    out.row(i) << p.x(), p.y(), p.z();
  }
  return out;
}

} // namespace tagmesh::bench
