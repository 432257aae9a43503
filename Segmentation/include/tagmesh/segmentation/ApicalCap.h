#pragma once
// An apical cap: a short-axis slice past the apex of the cavity but not of the epicardium
// shows a disk of myocardium and no blood pool. Experts draw its epicardium alone; the
// fit's apex and the markers in the disk need it. Its edge is weak where the apex lies on
// the diaphragm or the blur of the cavity's tip within the slab falls across it, so the
// search is pulled towards the radius the stack's narrowing predicts, about the centre of
// the next slice towards the base (a circle fitted to the cap's own edges there went to the
// liver's and the blur's: Dice 0.57-0.95 against 0.80-0.98 on six phantom caps). Judged
// against that slice at the same frame: tissue at its wall level, no wider than its
// epicardium, and an edge out of the disk on half the rays or more.
#include "tagmesh/segmentation/ShortAxisBoundary.h"

#include <optional>

namespace tagmesh {

struct ApicalCapOptions {
  double searchFrom = 0.5;     ///< the epicardium is searched between these fractions of the
  double searchTo = 1.4;       ///< expected radius (CapNeighbour)
  double maxRadiusRatio = 1.05; ///< the disk's mean radius over the neighbour's epicardium's, at most
  double minRadiusMm = 2.0;     ///< the disk's mean radius, at least
  double minLevelRatio = 0.7;   ///< the disk's level over the neighbour's wall level, within these
  double maxLevelRatio = 1.4;
  /// Rays whose level just beyond the disk differs from the disk's by this fraction of it: at
  /// least minEdgeFraction of them.
  double edgeStep = 0.2;
  double minEdgeFraction = 0.5;
  double radiusWeight = 20;     ///< the epicardium's pull towards the expected radius (thicknessWeight)
  double minFrameFraction = 0.75; ///< SegmentStudy: a slice is a cap at this fraction of its frames (with
                                  ///< those it shows a cavity in), or none
};

/// The next slice towards the base at the same frame.
struct CapNeighbour {
  double epiRadiusMm = 0; ///< mean distance of its epicardium from its centroid
  double wallLevel = 0;   ///< ShortAxisBoundary::wallLevel
  /// The cap's epicardial radius the stack's narrowing predicts (capRadiusMm).
  double expectedRadiusMm = 0;
};

/// The epicardial radius at distance `d23` beyond slice 2 (radius `r2`), slice 1 (radius
/// `r1`) `d12` before it: r^2 falls linearly along the axis towards the apex (a paraboloid's
/// tip). Without a narrowing slice 1 (r1 <= r2 or d12 <= 0), 0.75 r2; 0 where the paraboloid
/// ends before (under 0.45 r2: past the apex).
double capRadiusMm(double r1, double r2, double d12, double d23);

/// `b`'s figures as a neighbour (its in-plane pixel size `pixelMm`), the expected radius unset.
CapNeighbour capNeighbour(const ShortAxisBoundary& b, double pixelMm);

struct ApicalCapMeasures {
  double radiusRatio = 0, levelRatio = 0, edgeFraction = 0;
};

/// The cap's contours (endo empty) searched from `centre` (pixels) on the de-tagged frame,
/// or nothing when the slice shows no such disk. `measures`, when given, gets the figures
/// judged.
std::optional<ShortAxisBoundary> apicalCap(const FloatImage& detagged, const Eigen::Vector2d& centre, double pixelMm,
                                           const CapNeighbour& neighbour, const ShortAxisBoundaryOptions& boundary,
                                           const ApicalCapOptions& options = {},
                                           ApicalCapMeasures* measures = nullptr);

} // namespace tagmesh
