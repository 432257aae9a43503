#pragma once
// Slivers out of a deformed surface without changing its shape: the vertices of triangles
// below a radius-ratio floor move towards their 1-ring's centre within their tangent plane
// (tangential relaxation), a few steps, until no triangle is below the floor. Where the
// base-plane limit flattened the wall onto the base, LSD leaves nearly collinear triangles
// (radius ratio 0.002 on a phantom fit); relaxation moves those vertices a fraction of an
// edge along the surface. With a plane, no vertex is moved beyond it; `fixed` vertices (those
// carrying the landmarks) stay where they are, so the landmarks are met as before.
#include "tagmesh/deformation/BasePlaneLimit.h"
#include "tagmesh/deformation/MeshConnectivity.h"

#include <optional>
#include <vector>

namespace tagmesh {

struct SliverRelaxationOptions {
  double floor = 0.3;   ///< radius ratio below which a triangle's vertices are relaxed
  int maxSteps = 50;
  double step = 0.5;    ///< fraction of the tangential move towards the ring centre per step
  int ringGrowth = 1;   ///< rings around the sliver's vertices relaxed with them
};

struct SliverRelaxation {
  Eigen::MatrixX3d V;
  int movedVertices = 0;
  int steps = 0;
  double maxMove = 0; ///< mm, the largest distance a vertex moved
};

SliverRelaxation relaxSlivers(const TriangleMesh& mesh, const MeshConnectivity& connectivity,
                              const std::optional<Plane>& limit = std::nullopt,
                              const SliverRelaxationOptions& options = {}, const std::vector<int>& fixed = {});

} // namespace tagmesh
