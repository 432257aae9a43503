#pragma once
// The thin-plate-spline baseline of the original comparison: VTK's
// vtkThinPlateSplineTransform with the 3-D kernel U(r) = r (SetBasisToR), source landmarks
// on the model, target landmarks in the image, applied to every vertex.
#include "tagmesh/deformation/TriangleMesh.h"

namespace tagmesh {

TriangleMesh thinPlateSplineWarp(const TriangleMesh& mesh, const Eigen::MatrixX3d& source,
                                 const Eigen::MatrixX3d& target);

} // namespace tagmesh
