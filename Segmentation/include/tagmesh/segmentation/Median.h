#pragma once
// The median the stages use for robust levels and thicknesses.
#include <algorithm>
#include <vector>

namespace tagmesh {

/// The upper median of v (its element n / 2 in order); 0 when v is empty.
inline double median(std::vector<double> v)
{
  if (v.empty())
    return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

} // namespace tagmesh
