#include "tagmesh/deformation/LandmarkSliding.h"

#include "tagmesh/deformation/ConstrainedLaplacian.h"
#include "tagmesh/deformation/Laplacian.h"
#include "tagmesh/deformation/LaplacianSurfaceDeformation.h"
#include "tagmesh/deformation/MeshMeasures.h"
#include "tagmesh/deformation/SurfaceDistance.h"
#include "tagmesh/segmentation/Error.h"

#include <cmath>
#include <string>

namespace tagmesh {
std::vector<SurfacePoint> slideLandmarks(const TriangleMesh& mesh, std::shared_ptr<const MeshConnectivity> connectivity,
                                         const std::vector<SurfacePoint>& landmarks, const Eigen::MatrixX3d& targets,
                                         const SlidingOptions& o)
{
  if (static_cast<Eigen::Index>(landmarks.size()) != targets.rows())
    throw Error("landmark sliding: " + std::to_string(landmarks.size()) + " landmarks but " +
                std::to_string(targets.rows()) + " targets");
  if (!targets.allFinite())
    throw Error("landmark sliding: targets contain NaN or infinite coordinates");
  if (!(std::isfinite(o.softWeight) && o.softWeight > 0) || !(std::isfinite(o.radius) && o.radius >= 0) ||
      !(o.minCosine >= -1 && o.minCosine <= 1))
    throw Error("landmark sliding: soft weight must be positive, radius not negative, cosine in [-1, 1]");
  const MeshConnectivity& c = *connectivity;
  const ConstrainedLaplacian soft(connectivity, mesh, landmarks, o.softWeight, "landmark sliding");
  LsdOptions lsd;
  lsd.iterations = 0;
  const Eigen::MatrixX3d S = laplacianSurfaceDeformation(mesh, soft, targets, lsd);
  TriangleMesh onSoft{S, mesh.F};
  const Eigen::MatrixX3d start = surfacePointPositions(landmarks, onSoft);

  // A landmark may not slide to within half an edge of another: two controls that close,
  // with targets apart, would tear the surface between them.
  const double separation = 0.5 * meanEdgeLength(mesh);
  const Eigen::MatrixX3d original = surfacePointPositions(landmarks, mesh);
  Eigen::MatrixX3d placed = original; // on `mesh`: final for those done, original for the rest
  auto tooClose = [&](std::size_t k, const SurfacePoint& q) {
    const Eigen::Vector3d x = surfacePointPositions({q}, mesh).row(0).transpose();
    for (Eigen::Index j = 0; j < placed.rows(); ++j)
      if (j != static_cast<Eigen::Index>(k) && (placed.row(j).transpose() - x).norm() < separation)
        return true;
    return false;
  };

  std::vector<SurfacePoint> out = landmarks;
  std::vector<int> seen(static_cast<std::size_t>(mesh.F.rows()), -1), queue;
  for (std::size_t k = 0; k < landmarks.size(); ++k) {
    const SurfacePoint& p = landmarks[k];
    const int f0 = p.triangle >= 0 ? p.triangle : c.vertexFaces[c.faceStart[p.vertex]];
    const Eigen::Vector3d n0 = faceNormal(onSoft, f0), t = targets.row(static_cast<Eigen::Index>(k)).transpose(),
                          s0 = start.row(static_cast<Eigen::Index>(k)).transpose();
    double best = (s0 - t).squaredNorm();
    // Breadth-first over the triangles around the landmark whose corners lie within the radius.
    queue.assign(1, f0);
    seen[f0] = static_cast<int>(k);
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const int f = queue[q];
      if (faceNormal(onSoft, f).dot(n0) >= o.minCosine) {
        const Eigen::Vector3d a = S.row(mesh.F(f, 0)), b = S.row(mesh.F(f, 1)), cc = S.row(mesh.F(f, 2));
        const Eigen::Vector3d x = closestPointOnTriangle(t, a, b, cc);
        const double d = (x - t).squaredNorm();
        if (d < best && (x - s0).norm() <= o.radius) {
          const SurfacePoint slid = surfacePointIn(onSoft, f, x);
          if (!tooClose(k, slid)) {
            best = d;
            out[k] = slid;
          }
        }
      }
      for (int j = 0; j < 3; ++j) {
        const int v = mesh.F(f, j);
        if ((S.row(v).transpose() - s0).norm() > o.radius)
          continue;
        for (int r = c.faceStart[v]; r < c.faceStart[v + 1]; ++r) {
          const int g = c.vertexFaces[r];
          if (seen[g] != static_cast<int>(k)) {
            seen[g] = static_cast<int>(k);
            queue.push_back(g);
          }
        }
      }
    }
    placed.row(static_cast<Eigen::Index>(k)) = surfacePointPositions({out[k]}, mesh).row(0);
  }
  return out;
}

} // namespace tagmesh
