#include "tagmesh/segmentation/RayProfiles.h"

#include <algorithm>

namespace tagmesh {

RayProfiles rayProfiles(const FloatImage& image, const Eigen::Vector2d& centre, const std::vector<Eigen::Vector2d>& dirs,
                        double dr, int count)
{
  RayProfiles out;
  out.samples.assign(dirs.size(), std::vector<double>(count));
  out.last.assign(dirs.size(), count - 1);
  for (std::size_t k = 0; k < dirs.size(); ++k)
    for (int n = 0; n < count; ++n) {
      const Eigen::Vector2d p = centre + n * dr * dirs[k];
      if (!image.inside(p.x(), p.y())) {
        out.last[k] = std::min(out.last[k], std::max(0, n - 1));
        out.samples[k][n] = out.samples[k][std::max(0, n - 1)];
      } else
        out.samples[k][n] = image.sample(p.x(), p.y());
    }
  return out;
}

} // namespace tagmesh
