#pragma once
// Splitting a square system K x = 0 whose constrained unknowns are known: the free-free and
// free-constrained blocks, so that K_ff x_f = -K_fc x_c. Shared by the deformations that
// eliminate handles and fixed vertices.
#include <Eigen/Sparse>

#include <vector>

namespace tagmesh {

struct ConstrainedBlocks {
  std::vector<int> free;               ///< ids of the free unknowns, in order
  Eigen::SparseMatrix<double> ff, fc;  ///< K[free, free], K[free, constrained]
};

/// `constrained`: distinct ids in [0, K.rows()), in the order of the columns of fc.
ConstrainedBlocks constrainedBlocks(const Eigen::SparseMatrix<double>& K, const std::vector<int>& constrained);

} // namespace tagmesh
