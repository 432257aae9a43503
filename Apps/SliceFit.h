#pragma once
// The fit of one set of slice contours to a prepared model: landmarks (the contradicting
// pairs left out), the base plane, the planes that attract the surface, and the fold-free
// 4-filter framework; and the TPS baseline through the same pairs. `tagmesh fit` runs it
// once; the cross-validation once per slice left out.
#include "FitPipeline.h"

#include "tagmesh/deformation/FoldFreeFit.h"
#include "tagmesh/deformation/LandmarkEmbedding.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <vector>

namespace tagmesh::app {

struct SliceFit {
  LandmarkSet landmarks;          ///< the pairs the fit used
  nlohmann::json leftOut;         ///< the pairs left out as contradicting, listed
  EmbeddedLandmarks embedded;
  std::optional<Plane> base;
  std::vector<PlaneContours> planeContours; ///< the slices' contours (what the contour distance measures)
  int rings = 0;                  ///< apical rings among the attracting planes
  FoldFreeFit checked;
  double secondsLandmarks = 0;
};

/// The slices' contours with their planes, for contour attraction and its measure.
std::vector<PlaneContours> toPlaneContours(const std::vector<SliceContours>& slices);

/// Throws Error (one line) for fewer than 3 slices, when the landmarks cannot be paired or no
/// fold-free fit exists.
SliceFit fitSlices(const std::vector<SliceContours>& slices, const PreparedModel& prepared, const FitRequest& r);

/// The thin-plate spline of `input` (the model as given) through the fit's landmark pairs
/// (their model points on `model`, the prepared model).
TriangleMesh tpsBaseline(const SliceFit& fit, const TriangleMesh& model, const TriangleMesh& input);

} // namespace tagmesh::app
