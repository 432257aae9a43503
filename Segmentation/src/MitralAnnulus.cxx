#include "tagmesh/segmentation/MitralAnnulus.h"

#include <algorithm>
#include <cmath>

namespace tagmesh {

std::vector<double> annulusDepthBelowPlane(const SliceGeometry& sa, const std::vector<AnnulusFrame>& annulus)
{
  const int F = static_cast<int>(annulus.size());
  std::vector<double> depth(F, NAN);
  for (int f = 0; f < F; ++f) {
    const AnnulusFrame& a = annulus[f];
    if (a.points.empty())
      continue;
    Eigen::Vector3d n = sa.normal();
    if (n.dot(a.towardsApex) < 0)
      n = -n;
    double sum = 0;
    for (const Eigen::Vector3d& p : a.points)
      sum += n.dot(p - sa.center());
    depth[f] = sum / a.points.size();
  }
  std::vector<double> out(F, NAN);
  for (int f = 0; f < F; ++f) {
    if (std::isnan(depth[f]))
      continue;
    std::vector<double> near;
    for (int d : {-1, 0, 1})
      if (const double x = depth[(f + d + F) % F]; !std::isnan(x))
        near.push_back(x);
    std::sort(near.begin(), near.end());
    const std::size_t m = near.size() / 2;
    out[f] = near.size() % 2 ? near[m] : 0.5 * (near[m - 1] + near[m]);
  }
  return out;
}

} // namespace tagmesh
