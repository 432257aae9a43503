#pragma once
// Where a short-axis stack without long-axis contours sits along the LV. Without long-axis
// curves nothing in the contours marks the base or the apex: taking the most basal slice as
// the base and one slice gap past the most apical one as the apex squeezes a stack that
// covers part of the ventricle into a short model (and pairs the basal slice with the
// model's base rim, where its cut has no cavity). Instead the model's own radius profile is
// fitted to the slices' radii: an isotropic scale and the basal slice's depth below the base.
#include "tagmesh/landmarks/LVFrame.h"
#include "tagmesh/landmarks/SliceContours.h"

#include <optional>
#include <vector>

namespace tagmesh {

struct StackPlacement {
  double baseDepth = 0;  ///< mm from the base plane down to the most basal SA slice
  double length = 0;     ///< base to apex, mm
  double radiusRms = 0;  ///< mm: the scaled model's radii against the slices' radii
  int slices = 0;        ///< contours fitted (one per slice)
  bool epicardium = true; ///< the epicardial radii were fitted (else the endocardial)
};

/// The fit over the SA slices of `slices` (their epicardia when at least 3 slices have one,
/// else their endocardia; radii sqrt(area / pi)) of the model's radius profile along its
/// frame `model` (cuts perpendicular to its axis): the image depth z of each slice below the
/// most basal one (along image.axis) is predicted to have radius s * R((z + d) / s), for the
/// scale s and the basal slice's depth d below the base that minimise the squared misfit,
/// d at least minDepth (fraction of the length). std::nullopt with fewer than 3 such slices
/// or slices spanning less than 1 mm along the axis.
std::optional<StackPlacement> placeShortAxisStack(const std::vector<SliceContours>& slices, const LVFrame& image,
                                                  const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                                  const LVFrame& model, double minDepth);

} // namespace tagmesh
