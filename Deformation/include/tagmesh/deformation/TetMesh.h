#pragma once
// The plain volume mesh type: V is #V x 3 node positions (mm), T is #T x 4 node indices of
// linear tetrahedra, positively oriented (det[v1-v0, v2-v0, v3-v0] > 0).
#include <Eigen/Core>

namespace tagmesh {

struct TetMesh {
  Eigen::MatrixX3d V;
  Eigen::Matrix<int, Eigen::Dynamic, 4> T;
};

} // namespace tagmesh
