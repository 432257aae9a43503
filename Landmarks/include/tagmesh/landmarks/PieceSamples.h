#pragma once
// Landmarks on a long-axis curve drawn in pieces (gaps at the valve, the outflow tract, where
// the wall cannot be seen): each piece is sampled on its own and the model's curve is split
// the same way, so that no image landmark lies on the chord across a gap and no model
// landmark stands for wall the image does not show. A gap's ends are placed on the model's
// curve at the same fraction of the curve's turn: the angle, seen from the point halfway
// down the axis, from the curve's first end (0) to its last (1). That fraction does not
// depend on the ventricle's width or length, which the generic model does not share.
#include "tagmesh/landmarks/ContourSampling.h"
#include "tagmesh/landmarks/LVFrame.h"

#include <vector>

namespace tagmesh {

struct PairedSamples {
  std::vector<ArcPosition> image, model; ///< sample k of the image matches sample k of the model
  std::vector<char> atGap;               ///< sample k ends a piece at a gap (its match is the least sure)
};

/// Samples of the open image curve P (plane normal `imageNormal`) and of the model's curve M,
/// in the order of openContourSamples, about `count` in all (at least 2 per piece). A curve
/// without gaps gets openContourSamples on both, exactly. Throws Error as openContourSamples.
PairedSamples openPairedSamples(const Eigen::MatrixX3d& P, const LVFrame& imageFrame, const Eigen::Vector3d& imageNormal,
                                const Eigen::MatrixX3d& M, const LVFrame& modelFrame, const Eigen::Vector3d& modelNormal,
                                int count);

} // namespace tagmesh
