#pragma once
// Paired landmarks from the image contours of one frame and a generic model: image
// landmarks sampled on every contour; each image plane mapped to the model (same position
// relative to base and apex, same orientation relative to the long axis and reference),
// the model cut there, and the cut sampled by the same rule, so model landmark i matches
// image landmark i. Each model landmark is embedded in the model (triangle + barycentric).
#include "tagmesh/landmarks/LVFrame.h"
#include "tagmesh/landmarks/SliceContours.h"
#include "tagmesh/landmarks/StackPlacement.h"
#include "tagmesh/segmentation/LandmarkTable.h"

#include <optional>
#include <string>
#include <vector>

namespace tagmesh {

struct LandmarkOptions {
  int shortAxisPoints = 16; ///< per SA contour: 7 SA slices x 2 contours + 2 LA slices give about 270
  int longAxisPoints = 12;  ///< per LA contour, both ends included
  bool apex = true;         ///< one apex landmark per LA slice whose epicardium turns round the apex
  std::optional<Eigen::Vector3d> imageReference; ///< angle 0 in the image (patient mm), e.g. towards the RV
  std::optional<Eigen::Vector3d> modelReference; ///< the same anatomical direction in the model frame
  /// An SA plane that maps beyond the model's base (the image's base, from the LA contours'
  /// ends, lies below a basal slice that still shows myocardium) is paired with the model's
  /// cut this far inside it (fraction of base to apex) instead of missing the model. Without
  /// LA contours, the least depth of the most basal slice below the base (StackPlacement.h).
  double baseInset = 0.05;
  /// An apex point of the image (a guide-point file's APEX_POINT): one more landmark, paired
  /// with the model's apex vertex.
  std::optional<Eigen::Vector3d> apexPoint;
  /// Weight of a landmark at a piece's end next to a gap (times its contour's point weight):
  /// where the drawing stops the wall was least visible, and its place on the model is an
  /// estimate (PieceSamples.h). 1 by default: on the phantom, whose gap ends are drawn as
  /// well as the rest, 0.5 took the worst wide-gap subjects 0.06-0.07 mm farther (docs/fit.md).
  double gapEndWeight = 1.0;
};

struct PlaneCorrespondence {
  std::string slice;
  SliceRole role = SliceRole::SA;
  Eigen::Vector3d imagePoint, imageNormal, modelPoint, modelNormal;
  double relativePosition = 0; ///< 0 at the base, 1 at the apex (where the plane meets the axis)
  bool movedInsideBase = false; ///< an SA plane beyond the base, paired at LandmarkOptions::baseInset
};

struct LandmarkSet {
  std::vector<LandmarkPair> pairs;
  LVFrame imageFrame, modelFrame;
  std::vector<PlaneCorrespondence> planes;
  /// Without LA contours, from 3 SA slices on: where the model's radius profile puts the
  /// stack (imageFrame's base and length are then these).
  std::optional<StackPlacement> stackPlacement;
};

/// Each pair's weight is its contour's point weight where it was sampled (linear between
/// points), times gapEndWeight at a gap's end.
/// Throws Error naming the slice when a mapped plane misses the model, when the model's cut
/// lacks a contour the image has (e.g. no cavity), or for invalid counts.
LandmarkSet pairLandmarks(const std::vector<SliceContours>& slices, const Eigen::MatrixX3d& V,
                          const Eigen::MatrixX3i& F, const LandmarkOptions& options = {});

} // namespace tagmesh
