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

/// The pool a point in the cavity (a click, or the seed on this slice; pixels) falls in: the
/// best-scored candidate whose centre lies within its equivalent radius (at least 10 mm) of
/// the point, else a candidate at the point itself. The one candidate, weighted to win.
std::vector<BloodPoolCandidate> clickedCandidate(const std::vector<BloodPoolCandidate>& automatic,
                                                 const Eigen::Vector2d& point, double pixelMm);

/// One centre (pixels) per slice; each slice's candidates in order of preference. With fewer
/// than three slices having a candidate, each slice's first (none without one: it is left
/// out). Otherwise along the LV axis: of the lines through two slices' candidates, within 30
/// degrees of the first slice's normal, the one whose slices' best candidates within 10 mm
/// of it score most in sum (each score weighted by 1 - distance / 10 mm), refitted through
/// those; each slice takes its first candidate within 10 mm of that axis, else the point
/// where the axis crosses it (none off the image). Throws Error when no slice has one.
std::vector<std::optional<Eigen::Vector2d>>
chooseLVCentres(const std::vector<std::vector<BloodPoolCandidate>>& candidates,
                const std::vector<SliceGeometry>& geometry, const std::vector<std::string>& names);

} // namespace tagmesh
