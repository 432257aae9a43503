#pragma once
// A triangle mesh cut by a plane: the intersection polylines, each point embedded in the
// mesh (triangle id + barycentric coordinates), so samples taken along a cut can be placed
// on the surface exactly.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace tagmesh {

struct CutPolyline {
  Eigen::MatrixX3d points;     ///< on mesh edges, in order
  std::vector<int> triangles;  ///< triangles[s]: the triangle segment s (points s -> s+1) crosses
  /// Barycentric coordinates (of F.row(triangles[s])'s three vertices) of the start and end
  /// of segment s.
  std::vector<Eigen::Vector3d> segmentStart, segmentEnd;
  bool closed = true;          ///< false only where the mesh has a boundary
};

/// The cut of (V, F) by the plane through `point` with normal `normal`. Vertices on the plane
/// count as lying on its positive side, so every crossing is on an edge interior or at a
/// vertex of the positive side. Empty when the plane misses the mesh.
std::vector<CutPolyline> cutByPlane(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::Vector3d& point,
                                    const Eigen::Vector3d& normal);

/// Area enclosed by a closed polyline, projected on the plane of `normal`.
double enclosedArea(const Eigen::MatrixX3d& points, const Eigen::Vector3d& normal);
/// Area centroid of a closed, nearly planar polyline (triangle fan from its vertex mean).
Eigen::Vector3d loopCentroid(const Eigen::MatrixX3d& points);

} // namespace tagmesh
