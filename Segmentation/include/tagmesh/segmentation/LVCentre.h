#pragma once
// Finding the LV automatically: on each short-axis slice, bright round blobs (blood pools)
// of plausible size are candidates; across slices, the chosen centres must line up along the
// long axis, so the one candidate per slice nearest the line most slices agree on wins.
#include "tagmesh/segmentation/FloatImage.h"
#include "tagmesh/segmentation/SliceGeometry.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace tagmesh {

struct BloodPoolCandidate {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero(); ///< pixels
  double areaMm2 = 0;
  double circularity = 0; ///< 4 pi A / P^2, 1 for a disc
  double solidity = 0;    ///< area / convex hull area
  double score = 0;       ///< larger is more LV-like
};

/// Bright round regions of a de-tagged short-axis image, best first.
std::vector<BloodPoolCandidate> bloodPoolCandidates(const FloatImage& detagged, double pixelMm);

/// One centre (pixels) per slice: the best candidate of each slice, then, when three or more
/// slices have one, the candidate nearest the LV axis: the line through two slices'
/// candidates (of each slice's best three), within 45 degrees of the first slice's normal,
/// whose slices' best candidates within 10 mm of it score most in sum, refitted through
/// those. A slice
/// without a candidate gets none (it is left out); throws Error when no slice has one.
std::vector<std::optional<Eigen::Vector2d>>
chooseLVCentres(const std::vector<std::vector<BloodPoolCandidate>>& candidates,
                const std::vector<SliceGeometry>& geometry, const std::vector<std::string>& names);

} // namespace tagmesh
