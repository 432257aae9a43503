#include "tagmesh/segmentation/MitralAnnulus.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace tagmesh {

std::vector<double> annulusDepthBelowPlane(const SliceGeometry& sa, const std::vector<AnnulusFrame>& annulus,
                                           double maxViewSpreadMm)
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
    std::map<std::size_t, std::pair<double, int>> byView; // view -> (sum, count)
    for (std::size_t k = 0; k < a.points.size(); ++k) {
      const double d = n.dot(a.points[k] - sa.center());
      sum += d;
      auto& v = byView[a.views.size() == a.points.size() ? a.views[k] : 0];
      v.first += d;
      ++v.second;
    }
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& [view, v] : byView) {
      lo = std::min(lo, v.first / v.second);
      hi = std::max(hi, v.first / v.second);
    }
    depth[f] = hi - lo > maxViewSpreadMm ? NAN : sum / a.points.size();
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
