#pragma once
// Where the base is, from the long-axis views: the ends of each view's endocardial contour sit
// on the mitral annulus. A short-axis plane the annulus lies beyond (on the apex's side) at a
// frame cuts above the base there (the atrium, the AV groove's fat): in systole the base
// descends through the basal slices, and a bright mitral inflow ringed by fat looks like a
// small LV to the short-axis search.
#include "tagmesh/segmentation/SliceGeometry.h"

#include <Eigen/Core>

#include <vector>

namespace tagmesh {

struct AnnulusFrame {
  std::vector<Eigen::Vector3d> points;                     ///< patient mm; empty: no long-axis view
  std::vector<std::size_t> views;                          ///< each point's view (empty: all one view)
  Eigen::Vector3d towardsApex = Eigen::Vector3d::Zero();   ///< the LV axis of this frame, unit
};

/// Signed distance (mm) from the plane of `sa` to the annulus along the plane's normal turned
/// to the apex: positive when the annulus lies beyond the plane (the plane is above the
/// base). Each frame's mean over its points, then the median with the frames either side
/// (cyclic), against one view's stray ends. NaN for frames without points, and for frames
/// whose views' means differ by more than `maxViewSpreadMm` (one view's curves lost: a
/// small heart's view collapsed into its cavity put its ends 24 mm from the other's).
std::vector<double> annulusDepthBelowPlane(const SliceGeometry& sa, const std::vector<AnnulusFrame>& annulus,
                                           double maxViewSpreadMm = 10);

} // namespace tagmesh
