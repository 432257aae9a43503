#pragma once
// Endo- and epicardial contours of a long-axis slice: open curves from base to base round the
// apex. Rays from a point on the LV axis (taken from the short-axis contours) sweep the
// apical side with the short-axis dynamic programming; the curves end at the base, where
// the wall between them stops looking like myocardium (above the base the ring is blood
// and mediastinum).
#include "tagmesh/segmentation/ShortAxisBoundary.h"

#include <optional>

namespace tagmesh {

struct LongAxisBoundaryOptions {
  ShortAxisBoundaryOptions rays = [] {
    ShortAxisBoundaryOptions o;
    o.rays = 120;
    o.maxRadiusMm = 90;
    // Near the base the rays run along the wall and the endocardial edge fades: tissue
    // counts from the threshold on, which keeps the path from wandering (with the short-axis
    // edge width, ExampleData's LA contours were 0.02-0.08 mm farther from the truth).
    o.edgeWidthPx = 0;
    // The apex seen from mid-cavity is pointed: 11 px farther than the rays 25 degrees either
    // side on a plain cine phantom, where 1 px per ray cut across the cavity's tip 9 px short.
    // Not near the base, where the larger jumps let the curves' ends run 9 mm off.
    o.apexJumpPx = 1.5;
    o.apexJumpDeg = 50;
    return o;
  }();
  double halfSpanDeg = 155;     ///< rays cover apex direction +/- this
  double minWallRatio = 0.75;   ///< of the typical wall/blood ratio, where the base cuts the wall
  double apexWindowDeg = 50;    ///< rays within this of the apex direction are never cut as base
  double endoHookMm = 6.0;      ///< endocardial ends replaced by the straight wall before them (0 = off)
  /// Over 0 (the SA slices' wall in this frame): a wall found thinner than `thinWallRatio`
  /// of it is searched again, pulled towards it; the curves keep the first search's extent.
  double expectedWallMm = 0;
  double thinWallRatio = 0.5;
};

/// `centre`: pixels, inside the cavity on the long axis; `apexDirection`: in-plane unit vector
/// (pixels) from the centre towards the apex. `previous`: this slice's last frame, or null.
ShortAxisBoundary longAxisBoundary(const FloatImage& detagged, const Eigen::Vector2d& centre,
                                   const Eigen::Vector2d& apexDirection, double pixelMm,
                                   const LongAxisBoundaryOptions& options = {},
                                   const ShortAxisBoundary* previous = nullptr);

/// Where the blood pool ends along `direction` (pixels, unit) from `start` inside it: the first
/// of three steps of half a pixel whose intensity, averaged over 5 pixels across the line, is
/// under `level` (a fraction) of the pool's median within 2 pixels of `start`. No end within
/// `maxMm`: nothing.
std::optional<Eigen::Vector2d> poolEndAlong(const FloatImage& detagged, const Eigen::Vector2d& start,
                                            const Eigen::Vector2d& direction, double pixelMm, double level = 0.65,
                                            double maxMm = 90);

} // namespace tagmesh
