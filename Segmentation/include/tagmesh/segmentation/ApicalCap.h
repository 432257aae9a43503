#pragma once
// The apical cap: a short-axis slice past the cavity's apex cuts the LV's solid tip, a disc of
// myocardium with no blood pool, which experts draw with its epicardium alone. Found on the
// LV axis of the slices that do show the cavity, and held to the next slice's size and wall.
#include "tagmesh/segmentation/ShortAxisBoundary.h"

#include <optional>

namespace tagmesh {

/// The epicardium (endo empty) of an apical cap centred near `axisPoint` (pixels, where the
/// LV axis crosses the slice), or nothing when the slice shows no such disc: a pool as bright
/// nearer the neighbour's blood than its wall at its centre (60 % of the way), an edge farther out than `neighbour`'s epicardium
/// or under 3 mm, tissue whose level is not the neighbour's wall's (within a factor 1.6), or
/// a disc that differs from what lies beyond it by under 10 %.
/// `neighbour`: the nearest slice towards the base, with its cavity, at the same frame;
/// `expectedRadiusMm`: the disc's radius extrapolated from the slices before it (the edge
/// is faint against tagged tissue beyond, so each ray is pulled towards it).
std::optional<ShortAxisBoundary> apicalCapBoundary(const FloatImage& detagged, const Eigen::Vector2d& axisPoint,
                                                   double pixelMm, const ShortAxisBoundary& neighbour,
                                                   double expectedRadiusMm, const ShortAxisBoundaryOptions& options = {});

/// The cap's radius from the epicardial mean radii `r1` (the second slice before it) and `r2`
/// (the slice before it), at distances `d12` between those and `d2` from the second to the
/// cap: extrapolated along the stack, within 35-90 % of `r2` (`r1` <= 0: 60 %).
double expectedCapRadius(double r1, double r2, double d12, double d2);

} // namespace tagmesh
