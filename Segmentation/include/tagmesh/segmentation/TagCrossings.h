#pragma once
// Tag intersections at sub-pixel precision from the Gabor phase (in the manner of harmonic
// phase analysis): a crossing of two families' centre lines is where both phases equal pi,
// found by Newton's method on the complex responses interpolated between pixels along the
// family's nominal wave (demodulated, weighted bilinearly, modulated back), with the selected
// filters' wave vectors (2 pi k) as the Jacobian. Tag lines meeting a contour are the
// phase-pi crossings along the contour.
#include "tagmesh/segmentation/Contour2D.h"
#include "tagmesh/segmentation/GaborFilterBank.h"

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace tagmesh {

/// Phase of a family's response at (u, v), radians in (-pi, pi]: exact between pixels for
/// tags at the nominal spacing and angle, however few pixels a period spans.
double responsePhase(const TagFamilyResponse& r, const Eigen::Vector2d& p);
/// Magnitude of a family's response at (u, v).
double responseMagnitude(const TagFamilyResponse& r, const Eigen::Vector2d& p);

/// Tag lines of a family crossed going from `from` to `to` (signed, along the family's wave
/// vector): its phase unwrapped along the segment in steps of a fifth of its spacing, in
/// periods. The tissue carries its tag lines, so between two material points the count stays
/// what it was at end-diastole: an integer from one crossing to another.
double tagLinesCrossed(const TagFamilyResponse& r, const Eigen::Vector2d& from, const Eigen::Vector2d& to);

/// Moves `p` to the nearest crossing of a tag line of `a` with one of `b`. Returns false when
/// Newton does not converge within `iterations` (residual above 0.01 rad) or leaves the image.
bool refineTagCrossing(const TagFamilyResponse& a, const TagFamilyResponse& b, Eigen::Vector2d& p, int iterations = 12);

/// True when p lies inside `epi` and outside `endo` (an empty endo counts as nothing).
bool insideMyocardium(const Contour2D& endo, const Contour2D& epi, const Eigen::Vector2d& p);

/// The pixels (their centres) inside the myocardium, row by row.
std::vector<Eigen::Vector2d> myocardialPixels(const Contour2D& endo, const Contour2D& epi, int columns, int rows);

/// `fraction` of each family's median magnitude over the pixels `wall`: the least a crossing
/// must show of each (0 for no pixels).
std::pair<double, double> magnitudeFloors(const TagFamilyResponse& a, const TagFamilyResponse& b,
                                          const std::vector<Eigen::Vector2d>& wall, double fraction);

/// Every crossing inside the myocardium, from Newton started on each myocardial pixel, with
/// duplicates (closer than a third of the tag spacing) merged. Crossings where either
/// family's magnitude is below `minMagnitudeFraction` of its myocardial median are dropped.
std::vector<Eigen::Vector2d> detectTagCrossings(const TagFamilyResponse& a, const TagFamilyResponse& b,
                                                const Contour2D& endo, const Contour2D& epi,
                                                double minMagnitudeFraction = 0.3);

struct ContourTagPoint {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double position = 0; ///< index along the contour (fractional)
};

/// Points where tag lines of `family` (phase pi) cross the contour.
std::vector<ContourTagPoint> contourTagCrossings(const TagFamilyResponse& family, const Contour2D& contour);

} // namespace tagmesh
