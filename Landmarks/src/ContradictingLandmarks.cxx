#include "tagmesh/landmarks/ContradictingLandmarks.h"

#include "tagmesh/segmentation/Error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace tagmesh {

std::vector<Contradiction> contradictingLandmarks(const std::vector<LandmarkPair>& pairs, double spacing)
{
  if (!(std::isfinite(spacing) && spacing > 0))
    throw Error("landmarks: spacing must be positive, found " + std::to_string(spacing));
  std::vector<Contradiction> out;
  const std::size_t n = pairs.size();
  if (n < 2)
    return out;
  // Image/model scale: ratio of the RMS radii about the centroids.
  Eigen::Vector3d cm = Eigen::Vector3d::Zero(), ci = Eigen::Vector3d::Zero();
  for (const LandmarkPair& p : pairs) {
    cm += p.model / static_cast<double>(n);
    ci += p.image / static_cast<double>(n);
  }
  double rm = 0, ri = 0;
  for (const LandmarkPair& p : pairs) {
    rm += (p.model - cm).squaredNorm();
    ri += (p.image - ci).squaredNorm();
  }
  const double scale = rm > 0 ? std::sqrt(ri / rm) : 1.0;
  std::vector<char> dropped(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (dropped[i])
      continue;
    for (std::size_t j = i + 1; j < n; ++j) {
      if (dropped[j])
        continue;
      const double dm = (pairs[i].model - pairs[j].model).norm();
      if (dm >= spacing)
        continue;
      const double di = (pairs[i].image - pairs[j].image).norm();
      if (dm < 0.5 * spacing || std::abs(di - scale * dm) > std::max(scale * dm, 0.5 * spacing * scale)) {
        dropped[j] = 1;
        out.push_back({j, i, dm, di});
      }
    }
  }
  return out;
}

} // namespace tagmesh
