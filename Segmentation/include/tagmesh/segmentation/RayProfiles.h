#pragma once
// Intensity profiles along rays from a centre, as the boundary searches read an image.
#include "tagmesh/segmentation/FloatImage.h"

#include <Eigen/Core>

#include <vector>

namespace tagmesh {

struct RayProfiles {
  std::vector<std::vector<double>> samples; ///< per ray, `count` bilinear samples `dr` px apart from the centre
  std::vector<int> last;                    ///< per ray, the last sample on the image (the rest repeat it)
};

/// Profiles of `image` from `centre` along the unit `dirs`.
RayProfiles rayProfiles(const FloatImage& image, const Eigen::Vector2d& centre, const std::vector<Eigen::Vector2d>& dirs,
                        double dr, int count);

} // namespace tagmesh
