#include "tagmesh/deformation/TextureDeformation.h"

#include "tagmesh/deformation/Laplacian.h"
#include "tagmesh/deformation/ScreenMask.h"
#include "tagmesh/deformation/VisibleVertices.h"
#include "tagmesh/segmentation/Error.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>

namespace tagmesh {

TextureDeformation textureDeformation(const TriangleMesh& mesh, const FloatImage& weights, const ViewCamera& camera,
                                      const TextureDeformationOptions& o)
{
  if (mesh.V.rows() == 0 || mesh.F.rows() == 0)
    throw Error("texture deformation: the mesh is empty");
  if (!mesh.V.allFinite())
    throw Error("texture deformation: the mesh has non-finite vertex coordinates");
  if (weights.empty())
    throw Error("texture deformation: the weight image is empty");
  validateCamera(camera);
  if (o.alongNormal ? !std::isfinite(o.magnitude) : !o.displacement.allFinite())
    throw Error("texture deformation: the displacement is not a finite number");
  const Eigen::Index n = mesh.V.rows();
  const TextureProjection p = projectToTexture(mesh.V, camera);
  TextureDeformation out;
  if (o.visibleOnly) {
    out.visible = visibleVertices(mesh, camera, p);
  } else { // no depth buffer: every vertex in front of the camera and inside the view counts
    out.visible.assign(n, false);
    for (Eigen::Index i = 0; i < n; ++i)
      out.visible[i] = p.depth(i) > 0 && p.texture(i, 0) >= 0 && p.texture(i, 0) <= 1 && p.texture(i, 1) >= 0 &&
                       p.texture(i, 1) <= 1;
  }
  out.weight = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i)
    if (p.depth(i) > 0 && (out.visible[i] || !o.visibleOnly))
      out.weight(i) = sampleAtTexture(weights, p.texture(i, 0), p.texture(i, 1));
  Eigen::MatrixX3d D(n, 3);
  if (o.alongNormal) {
    Eigen::MatrixX3d N = vertexNormals(mesh);
    // One orientation for the whole surface (a per-vertex flip would tear it where the normal
    // is perpendicular to the view): the one the weighted region shows to the camera.
    double facing = 0;
    for (Eigen::Index i = 0; i < n; ++i)
      facing += out.weight(i) * N.row(i).dot(camera.position.transpose() - mesh.V.row(i));
    if (facing < 0)
      N = -N;
    D = o.magnitude * N;
  } else {
    D.rowwise() = o.displacement.transpose();
  }
  out.displacement = D.array().colwise() * out.weight.array();
  out.mesh = mesh;
  out.mesh.V += out.displacement;
  return out;
}

TextureDeformationMeasures measureTextureDeformation(const TriangleMesh& before, const TextureDeformation& r,
                                                     double requested)
{
  TextureDeformationMeasures m;
  m.requested = requested;
  for (Eigen::Index i = 0; i < r.weight.size(); ++i) {
    m.maxDisplacement = std::max(m.maxDisplacement, r.displacement.row(i).norm());
    m.movedVertices += r.weight(i) > 0;
  }
  auto normal = [](const TriangleMesh& t, Eigen::Index f) {
    const Eigen::Vector3d a = t.V.row(t.F(f, 0)), b = t.V.row(t.F(f, 1)), c = t.V.row(t.F(f, 2));
    return Eigen::Vector3d((b - a).cross(c - a).normalized());
  };
  auto angle = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / M_PI;
  };
  // Each undirected edge with the triangles on it.
  std::map<std::pair<int, int>, std::vector<Eigen::Index>> edges;
  for (Eigen::Index f = 0; f < before.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      int a = before.F(f, k), b = before.F(f, (k + 1) % 3);
      edges[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  for (const auto& [e, faces] : edges) {
    const double len = (before.V.row(e.first) - before.V.row(e.second)).norm();
    if (len > 0)
      m.maxGradient =
          std::max(m.maxGradient, (r.displacement.row(e.first) - r.displacement.row(e.second)).norm() / len);
    if (faces.size() == 2 && (r.weight(e.first) > 0 || r.weight(e.second) > 0)) {
      const double was = angle(normal(before, faces[0]), normal(before, faces[1]));
      const double now = angle(normal(r.mesh, faces[0]), normal(r.mesh, faces[1]));
      if (std::isfinite(now) && std::isfinite(was))
        m.maxCreaseDeg = std::max(m.maxCreaseDeg, now - was);
    }
  }
  return m;
}

} // namespace tagmesh
