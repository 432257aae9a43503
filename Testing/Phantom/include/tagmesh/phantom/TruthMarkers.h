#pragma once
// Exact material markers: on each SA slice, where tag plane i of family 1 and tag plane j of
// family 2, deformed with the tissue, cross the slice's centre plane at time t (through-plane
// motion included), kept when that point lies in the myocardium. The id depends only on
// (slice, i, j), so it persists across frames. With a breath-hold shift the tag planes stay
// where the scanner put them and the shifted heart is tagged where it is.
#include "tagmesh/phantom/Anatomy.h"
#include "tagmesh/phantom/ImagingPlan.h"

#include <Eigen/Core>

#include <vector>

namespace tagmesh::phantom {

struct TruthMarker {
  long id = 0;
  int i = 0, j = 0;
  Eigen::Vector3d x; ///< scanner LPS mm
};

/// Markers of SA slice `sliceIndex` (its position in plan.slices) at every time in `times`.
/// Result[f] holds the markers of frame f.
std::vector<std::vector<TruthMarker>> truthMarkers(const Anatomy& anatomy, const ImagingPlan& plan, int sliceIndex,
                                                   const std::vector<double>& times);

long markerId(int sliceIndex, int i, int j);

} // namespace tagmesh::phantom
