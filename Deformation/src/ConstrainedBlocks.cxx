#include "tagmesh/deformation/ConstrainedBlocks.h"

namespace tagmesh {

ConstrainedBlocks constrainedBlocks(const Eigen::SparseMatrix<double>& K, const std::vector<int>& constrained)
{
  const Eigen::Index n = K.rows();
  std::vector<int> role(n, -1), freeIndex(n, -1);
  for (std::size_t k = 0; k < constrained.size(); ++k)
    role[constrained[k]] = static_cast<int>(k);
  ConstrainedBlocks b;
  for (Eigen::Index i = 0; i < n; ++i)
    if (role[i] < 0) {
      freeIndex[i] = static_cast<int>(b.free.size());
      b.free.push_back(static_cast<int>(i));
    }
  std::vector<Eigen::Triplet<double>> ff, fc;
  for (int c = 0; c < K.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      if (freeIndex[r] < 0)
        continue;
      if (freeIndex[c] >= 0)
        ff.emplace_back(freeIndex[r], freeIndex[c], it.value());
      else
        fc.emplace_back(freeIndex[r], role[c], it.value());
    }
  b.ff.resize(static_cast<Eigen::Index>(b.free.size()), static_cast<Eigen::Index>(b.free.size()));
  b.ff.setFromTriplets(ff.begin(), ff.end());
  b.fc.resize(static_cast<Eigen::Index>(b.free.size()), static_cast<Eigen::Index>(constrained.size()));
  b.fc.setFromTriplets(fc.begin(), fc.end());
  return b;
}

} // namespace tagmesh
