#include "tagmesh/deformation/SliverRelaxation.h"

#include "tagmesh/deformation/TriangleQuality.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <set>
#include <vector>

namespace tagmesh {
namespace {

/// Vertices of the triangles below `floor`, grown by `rings` 1-rings.
std::vector<int> sliverVertices(const TriangleMesh& m, const MeshConnectivity& c, double floor, int rings)
{
  const Eigen::VectorXd q = radiusRatios(m);
  std::set<int> out;
  for (Eigen::Index f = 0; f < q.size(); ++f)
    if (q[f] < floor)
      for (int j = 0; j < 3; ++j)
        out.insert(m.F(f, j));
  for (int r = 0; r < rings; ++r) {
    const std::set<int> seed = out;
    for (int v : seed)
      for (int k = c.ringStart[v]; k < c.ringStart[v + 1]; ++k)
        out.insert(c.ring[k]);
  }
  return {out.begin(), out.end()};
}

Eigen::Vector3d vertexNormal(const TriangleMesh& m, const MeshConnectivity& c, int v)
{
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (int k = c.faceStart[v]; k < c.faceStart[v + 1]; ++k) {
    const int f = c.vertexFaces[k];
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), d = m.V.row(m.F(f, 2));
    n += (b - a).cross(d - a);
  }
  return n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : n;
}

} // namespace

SliverRelaxation relaxSlivers(const TriangleMesh& mesh, const MeshConnectivity& c, const std::optional<Plane>& limit,
                              const SliverRelaxationOptions& o, const std::vector<int>& fixed)
{
  std::vector<char> held(mesh.V.rows(), 0);
  for (int v : fixed)
    held[v] = 1;
  TriangleMesh m = mesh;
  SliverRelaxation out;
  std::set<int> moved;
  for (; out.steps < o.maxSteps; ++out.steps) {
    const std::vector<int> verts = sliverVertices(m, c, o.floor, o.ringGrowth);
    if (verts.empty())
      break;
    Eigen::MatrixX3d next = m.V;
    for (int v : verts) {
      if (held[v])
        continue;
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (int k = c.ringStart[v]; k < c.ringStart[v + 1]; ++k)
        centre += m.V.row(c.ring[k]).transpose();
      centre /= std::max(1, c.ringSize(v));
      const Eigen::Vector3d x = m.V.row(v), n = vertexNormal(m, c, v);
      Eigen::Vector3d d = centre - x;
      d -= d.dot(n) * n;
      Eigen::Vector3d y = x + o.step * d;
      if (limit && limit->signedDistance(y) > 0)
        y -= limit->signedDistance(y) * limit->normal;
      next.row(v) = y.transpose();
      moved.insert(v);
    }
    m.V = std::move(next);
  }
  out.V = std::move(m.V);
  out.movedVertices = static_cast<int>(moved.size());
  out.maxMove = out.movedVertices ? (out.V - mesh.V).rowwise().norm().maxCoeff() : 0.0;
  return out;
}

} // namespace tagmesh
