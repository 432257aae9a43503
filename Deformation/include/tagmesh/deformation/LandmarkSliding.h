#pragma once
// Landmarks slid along the model before LSD. A model landmark is where the model's cut by
// the mapped slice plane is sampled at the same arc-length fraction as the image contour, so
// it matches its image landmark only roughly along the surface: after the global similarity
// the pairs of ExampleData's demo are 0.65 mm apart tangentially and 0.41 mm normally. LSD
// through such pairs shears the mesh, and the shear bends the surface between landmarks.
// One step of non-rigid closest-point matching removes most of it: a soft LSD (landmark
// weight well below 1) moves the model most of the way towards the image landmarks, and each
// landmark is moved to the point of that soft surface nearest its image landmark, within a
// radius and on a part of the surface facing the same way (so an endocardial landmark stays
// on the endocardium). The new points keep their triangle and barycentric coordinates, which
// are valid on the undeformed mesh too (same triangles). No landmark slides to within half
// an edge of another.
#include "tagmesh/deformation/MeshConnectivity.h"
#include "tagmesh/deformation/SurfacePoints.h"

#include <memory>
#include <vector>

namespace tagmesh {

struct SlidingOptions {
  double softWeight = 0.3; ///< landmark weight of the soft LSD (the fit's LSD uses 100)
  double radius = 6.0;     ///< mm a landmark may move along the soft surface
  double minCosine = 0.5;  ///< a triangle it moves to faces within 60 degrees of its own
};

/// The landmarks (points of `mesh`) slid towards `targets` (m x 3). Throws Error for
/// mismatched counts, non-finite targets or invalid options.
std::vector<SurfacePoint> slideLandmarks(const TriangleMesh& mesh, std::shared_ptr<const MeshConnectivity> connectivity,
                                         const std::vector<SurfacePoint>& landmarks, const Eigen::MatrixX3d& targets,
                                         const SlidingOptions& options = {});

} // namespace tagmesh
