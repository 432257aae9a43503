#pragma once
// The myocardium ends at the base plane (the valve plane, given by the ends of the long-axis
// contours): no part of a fitted surface may lie beyond it. LSD meets the landmarks but
// continues the surface beyond the last of them, so a model whose base rim rises between the
// long-axis planes, or is slanted, ends up above the image's base. The limit is an
// inequality, kept by an active set: the vertices found beyond the plane become control
// points with their projections onto the plane as targets, and LSD is solved again, until no
// vertex is beyond it.
#include "tagmesh/deformation/ConstrainedLaplacian.h"
#include "tagmesh/deformation/LaplacianSurfaceDeformation.h"

#include <memory>
#include <vector>

namespace tagmesh {

struct Plane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); ///< unit, pointing to the side that is "beyond"
  double signedDistance(const Eigen::Vector3d& x) const { return (x - point).dot(normal); }
};

/// The base plane through the long-axis contours' base ends (least squares; the normal turned
/// along `axis`, apex to base; `axis` itself when the ends span no plane, e.g. one long-axis
/// slice), moved out just enough that no landmark lies beyond it: a limit must not fight
/// the landmarks. Throws Error for fewer than 3 ends or a non-finite input.
Plane basePlaneThrough(const Eigen::MatrixX3d& ends, const Eigen::Vector3d& axis, const Eigen::MatrixX3d& landmarks);

struct BaseLimitOptions {
  double tolerance = 0.05; ///< mm beyond the plane that counts as beyond
  int maxRounds = 10;      ///< solves after the first
};

struct LimitedDeformation {
  Eigen::MatrixX3d V;                  ///< the deformed vertices
  std::vector<SurfacePoint> controls;  ///< the landmarks, then the limited vertices
  Eigen::MatrixX3d targets;            ///< the controls' targets (limited vertices: on the plane)
  std::shared_ptr<const ConstrainedLaplacian> system; ///< factored for `controls`
  int limitedVertices = 0;             ///< vertices held on the plane
  int rounds = 0;                      ///< solves after the first
};

/// LSD of `mesh` (the globally aligned model) taking `landmarks` to `targets`, with no vertex
/// beyond `base`; `scales` weigh the landmarks relative to LSD's weight (all 1 when empty;
/// the held vertices have 1). Throws Error when the active set has not settled after maxRounds.
LimitedDeformation laplacianDeformationBelowPlane(const TriangleMesh& mesh,
                                                  std::shared_ptr<const MeshConnectivity> connectivity,
                                                  const std::vector<SurfacePoint>& landmarks,
                                                  const Eigen::MatrixX3d& targets, const Plane& base,
                                                  const LsdOptions& lsd = {}, const BaseLimitOptions& options = {},
                                                  const Eigen::VectorXd& scales = {});

} // namespace tagmesh
