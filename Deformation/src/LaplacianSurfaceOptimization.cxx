#include "tagmesh/deformation/LaplacianSurfaceOptimization.h"

#include "tagmesh/deformation/Laplacian.h"
#include "tagmesh/deformation/SurfaceDistance.h"
#include "tagmesh/segmentation/Error.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace tagmesh {

const char* toString(LsoTarget target)
{
  switch (target) {
  case LsoTarget::Zero: return "zero";
  case LsoTarget::CotangentNormals: return "cotangent";
  case LsoTarget::NormalProjected: return "normal";
  }
  return "?";
}

Eigen::MatrixX3d lsoTargetDelta(const TriangleMesh& mesh, const MeshConnectivity& c, LsoTarget target)
{
  switch (target) {
  case LsoTarget::Zero: return Eigen::MatrixX3d::Zero(mesh.V.rows(), 3);
  case LsoTarget::CotangentNormals: return cotangentDelta(mesh, c);
  case LsoTarget::NormalProjected: break;
  }
  const Eigen::MatrixX3d d = c.L * mesh.V;
  const Eigen::MatrixX3d n = vertexNormals(mesh);
  return n.array().colwise() * (d.array() * n.array()).rowwise().sum();
}

namespace {

/// Crease edges (by index into c.edges).
std::vector<char> creaseEdges(const TriangleMesh& m, const MeshConnectivity& c, double degrees)
{
  std::vector<char> out(c.edges.size(), 0);
  if (degrees <= 0)
    return out;
  const double cosLimit = std::cos(degrees * M_PI / 180.0);
  for (std::size_t e = 0; e < c.edges.size(); ++e)
    out[e] = c.edgeFaces[e][1] < 0 || faceNormal(m, c.edgeFaces[e][0]).dot(faceNormal(m, c.edgeFaces[e][1])) < cosLimit;
  return out;
}

/// Vertices of crease edges and their one-rings.
std::vector<char> creaseBand(const MeshConnectivity& c, const std::vector<char>& crease)
{
  std::vector<char> on(c.vertexCount, 0);
  for (std::size_t e = 0; e < c.edges.size(); ++e)
    if (crease[e])
      on[c.edges[e][0]] = on[c.edges[e][1]] = 1;
  std::vector<char> band = on;
  for (Eigen::Index i = 0; i < c.vertexCount; ++i)
    if (on[i])
      for (int k = c.ringStart[i]; k < c.ringStart[i + 1]; ++k)
        band[c.ring[k]] = 1;
  return band;
}

/// The LSO target when creases are not anchored: on the creases and their one-rings the
/// mesh's own uniform Laplacian, so those rows ask for no change there and the creases keep
/// their shape (projectBack() then puts that band back exactly).
Eigen::MatrixX3d unanchoredCreaseDelta(const TriangleMesh& mesh, const MeshConnectivity& c,
                                       const std::vector<char>& crease, LsoTarget target)
{
  Eigen::MatrixX3d delta = lsoTargetDelta(mesh, c, target);
  const std::vector<char> band = creaseBand(c, crease);
  const Eigen::MatrixX3d own = c.L * mesh.V;
  for (Eigen::Index i = 0; i < c.vertexCount; ++i)
    if (band[i])
      delta.row(i) = own.row(i);
  return delta;
}

/// Moves the free vertices of `out` back onto `input`: crease vertices and their one-rings to
/// where they were, the others onto the nearest triangle around them (two rings of the input,
/// enough for the short moves of a relaxation).
void projectBack(TriangleMesh& out, const TriangleMesh& input, const MeshConnectivity& c,
                 const std::vector<char>& crease, const std::vector<char>& held, bool surface)
{
  // The crease vertices and their one-rings stay as they were: sliding along a crease, or
  // across it, cuts its corners.
  const std::vector<char> keep = creaseBand(c, crease);
  std::vector<int> candidates;
  for (Eigen::Index i = 0; i < c.vertexCount; ++i) {
    if (held[i] || (!keep[i] && !surface))
      continue;
    const Eigen::Vector3d p = out.V.row(i);
    Eigen::Vector3d best = p;
    double bestD = 1e300;
    candidates.assign(1, static_cast<int>(i));
    for (int k = c.ringStart[i]; k < c.ringStart[i + 1]; ++k)
      candidates.push_back(c.ring[k]);
    if (keep[i]) {
      best = input.V.row(i).transpose();
    } else {
      for (int v : candidates)
        for (int k = c.faceStart[v]; k < c.faceStart[v + 1]; ++k) {
          const int f = c.vertexFaces[k];
          const Eigen::Vector3d q = closestPointOnTriangle(p, input.V.row(input.F(f, 0)), input.V.row(input.F(f, 1)),
                                                           input.V.row(input.F(f, 2)));
          const double d = (q - p).squaredNorm();
          if (d < bestD) {
            bestD = d;
            best = q;
          }
        }
    }
    out.V.row(i) = best.transpose();
  }
}

std::vector<char> heldVertices(const TriangleMesh& m, const std::vector<SurfacePoint>& points)
{
  std::vector<char> held(m.V.rows(), 0);
  for (const SurfacePoint& p : points) {
    if (p.triangle < 0)
      held[p.vertex] = 1;
    else
      for (int k = 0; k < 3; ++k)
        held[m.F(p.triangle, k)] = 1;
  }
  return held;
}

} // namespace

std::vector<int> featureVertices(const TriangleMesh& m, const MeshConnectivity& c, double degrees)
{
  const std::vector<char> crease = creaseEdges(m, c, degrees);
  std::vector<char> mark(c.vertexCount, 0);
  for (std::size_t e = 0; e < c.edges.size(); ++e)
    if (crease[e])
      mark[c.edges[e][0]] = mark[c.edges[e][1]] = 1;
  std::vector<int> out;
  for (Eigen::Index i = 0; i < c.vertexCount; ++i)
    if (mark[i])
      out.push_back(static_cast<int>(i));
  return out;
}

TriangleMesh laplacianSurfaceOptimization(const TriangleMesh& mesh, const std::vector<SurfacePoint>& anchors,
                                          const Eigen::MatrixX3d& anchorTargets, const LsoOptions& o)
{
  return laplacianSurfaceOptimization(mesh, MeshConnectivity::build(mesh.F, mesh.V.rows()), anchors, anchorTargets, o);
}

TriangleMesh laplacianSurfaceOptimization(const TriangleMesh& mesh, std::shared_ptr<const MeshConnectivity> c,
                                          const std::vector<SurfacePoint>& anchors, const Eigen::MatrixX3d& anchorTargets,
                                          const LsoOptions& o)
{
  if (anchorTargets.rows() != static_cast<Eigen::Index>(anchors.size()))
    throw Error("LSO: " + std::to_string(anchors.size()) + " anchors but " + std::to_string(anchorTargets.rows()) +
                " anchor targets");
  std::vector<SurfacePoint> all = anchors;
  Eigen::MatrixX3d targets = anchorTargets;
  if (o.anchorFeatures) {
    // Crease vertices join the anchors, held where they are.
    const std::vector<int> creases = featureVertices(mesh, *c, o.featureAngle);
    targets.conservativeResize(anchors.size() + creases.size(), 3);
    for (std::size_t k = 0; k < creases.size(); ++k) {
      all.push_back(SurfacePoint::atVertex(creases[k]));
      targets.row(anchors.size() + k) = mesh.V.row(creases[k]);
    }
  }
  const ConstrainedLaplacian system(c, mesh, all, o.weight, "LSO");
  if (!o.anchorFeatures)
    return laplacianSurfaceOptimization(mesh, system, targets, o);
  TriangleMesh out = mesh;
  out.V = system.solve(lsoTargetDelta(mesh, *c, o.target), targets);
  projectBack(out, mesh, *c, std::vector<char>(c->edges.size(), 0), heldVertices(mesh, all), o.projectToInput);
  return out;
}

TriangleMesh laplacianSurfaceOptimization(const TriangleMesh& mesh, const ConstrainedLaplacian& system,
                                          const Eigen::MatrixX3d& anchorTargets, const LsoOptions& o)
{
  const MeshConnectivity& c = system.connectivity();
  TriangleMesh out = mesh;
  const std::vector<char> crease = creaseEdges(mesh, c, o.featureAngle);
  out.V = system.solve(unanchoredCreaseDelta(mesh, c, crease, o.target), anchorTargets);
  projectBack(out, mesh, c, crease, heldVertices(mesh, system.points()), o.projectToInput);
  return out;
}

} // namespace tagmesh
