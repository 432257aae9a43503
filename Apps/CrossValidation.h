#pragma once
// The honest accuracy figure a user can quote for their own data: each SA slice left out of
// the fit in turn, and the distance of its contour points to that fit (mean, p95, max per
// slice and overall), beside the TPS baseline through the same pairs and the paper's exact
// fit (--exact: contours as given, landmarks interpolated).
#include "SliceFit.h"

#include <functional>

namespace tagmesh::app {

struct CrossValidationInput {
  std::vector<SliceContours> fitted;    ///< the slices as the fit uses them (smoothed, corrected)
  std::vector<SliceContours> reference; ///< the contour points each held-out slice is measured by
  std::vector<SliceContours> given;     ///< as given: what the exact fit uses
};

/// {"slices": [{"slice", "fit": {mean, p95, max, points} | {"refused": why}, "tps", "exact"}],
///  "overall": {"fit", "tps", "exact"}}. Needs 3 SA slices; throws Error with fewer.
nlohmann::json crossValidate(const CrossValidationInput& in, const PreparedModel& prepared, const TriangleMesh& input,
                             const FitRequest& r, const std::function<void(double)>& progress);

} // namespace tagmesh::app
