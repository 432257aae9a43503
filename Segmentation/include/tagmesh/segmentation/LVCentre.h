#pragma once
// Finding the LV automatically: on each short-axis slice, bright round blobs (blood pools)
// of plausible size are candidates; across slices, the chosen centres must line up along the
// long axis, so the one candidate per slice nearest the line through the best ones wins.
#include "tagmesh/segmentation/FloatImage.h"
#include "tagmesh/segmentation/SliceGeometry.h"

#include <Eigen/Core>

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

/// One centre (pixels) per slice: the best candidate of each slice, then, when there are
/// three or more slices, the candidate nearest the robust 3D line through them. Throws
/// Error naming the slice when a slice has no candidate.
std::vector<Eigen::Vector2d> chooseLVCentres(const std::vector<std::vector<BloodPoolCandidate>>& candidates,
                                             const std::vector<SliceGeometry>& geometry,
                                             const std::vector<std::string>& names);

} // namespace tagmesh
