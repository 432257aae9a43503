#pragma once
// Breath-hold shifts refined against the fit: the SA-LA crossings (SliceAlignment.h) place
// each slice by the few points where other slices' contours cross it, each off by the
// drawing's noise. The fitted surface cut by a slice's plane is the other slices' and the
// model's word on where that slice's whole contour belongs. Each round moves every slice by
// the mean in-plane offset of its contour to that cut (the pairs of contour attraction) and
// fits again; the soft landmarks let the surface follow a slice only part of the way, so the
// offsets shrink from round to round.
#include "SliceFit.h"

#include "tagmesh/landmarks/SliceAlignment.h"

#include <map>

namespace tagmesh::app {

/// Each slice's mean in-plane offset from its contours to `surface`'s cut by its plane
/// (zero where fewer than minPairs cut points pair with its contours).
SliceAlignment offsetsToSurface(const std::vector<SliceContours>& slices, const TriangleMesh& surface, int minPairs);

struct SliceRealignment {
  std::vector<SliceContours> slices;       ///< moved
  std::map<std::string, Eigen::Vector3d> shifts; ///< what each slice was moved by, mm
  int rounds = 0;
  double lastLargestMm = 0; ///< the largest move of the last round
};

/// Up to maxRounds rounds of fit and move; `slices` as given when the options turn it off.
SliceRealignment realignToFit(const std::vector<SliceContours>& slices, const PreparedModel& prepared,
                              const FitRequest& request, const SliceRealignmentOptions& options);

} // namespace tagmesh::app
