#include "tagmesh/landmarks/ContourGaps.h"

#include <algorithm>

namespace tagmesh {

double gapThreshold(const Eigen::MatrixX3d& P)
{
  if (P.rows() < 2)
    return 0;
  std::vector<double> steps;
  for (Eigen::Index i = 1; i < P.rows(); ++i)
    steps.push_back((P.row(i) - P.row(i - 1)).norm());
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return 5 * steps[steps.size() / 2];
}

std::vector<Eigen::Index> contourGaps(const Eigen::MatrixX3d& P, bool closed)
{
  std::vector<Eigen::Index> out;
  const Eigen::Index n = P.rows();
  const double gap = gapThreshold(P);
  for (Eigen::Index i = 0; i + 1 < n; ++i)
    if ((P.row(i + 1) - P.row(i)).norm() > gap)
      out.push_back(i);
  if (closed && n >= 2 && (P.row(0) - P.row(n - 1)).norm() > gap)
    out.push_back(n - 1);
  return out;
}

} // namespace tagmesh
