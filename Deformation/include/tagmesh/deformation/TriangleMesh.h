#pragma once
// The plain mesh type of the math: V is #V x 3 vertex positions (mm, patient LPS unless a
// file says otherwise), F is #F x 3 vertex indices, counter-clockwise seen from outside.
#include <Eigen/Core>

namespace tagmesh {

struct TriangleMesh {
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;
};

} // namespace tagmesh
