#pragma once
// Endo- and epicardial contours of one short-axis slice frame by dynamic programming on rays
// from the LV centre (the de-tagged image, pixel units). The endocardium is the bright-to-dark
// edge around the blood pool (at its half level), the epicardium the strongest edge of either
// sign beyond it that crosses no bright layer (fat, RV blood) on the way, with the wall
// thickness kept smooth around the ventricle (shape coupling). When the previous
// frame's contours are given, the search stays in a band around them (temporal consistency).
#include "tagmesh/segmentation/Contour2D.h"
#include "tagmesh/segmentation/FloatImage.h"

namespace tagmesh {

struct ShortAxisBoundaryOptions {
  int rays = 96;
  double startAngleDeg = 0;   ///< first ray, degrees from +u towards +v
  double spanDeg = 360;       ///< under 360: an open contour over [start, start + span]
  double radialStep = 0.25;   ///< pixels between samples along a ray
  /// An open span (a long-axis view): the endocardium's radius may change by this much from
  /// one ray to the next within apexJumpDeg of the span's middle (the apex), 1 px elsewhere.
  double apexJumpPx = 1.0;
  double apexJumpDeg = 0;
  double maxRadiusMm = 50.0;  ///< search limit from the centre
  double minWallMm = 3.0;     ///< wall thickness limits
  double maxWallMm = 20.0;
  double smoothingSigma = 1.0; ///< pixels, Gaussian before taking gradients
  double thicknessWeight = 2.0; ///< pull towards the median wall thickness (shape coupling)
  double edgeWidthPx = 1.0;    ///< endocardium: tissue within this of the threshold crossing is free
  /// Epicardium: each run of samples brighter than the wall that a candidate lies beyond
  /// (fat, RV blood) costs 1 per pixel (a full blood/tissue edge gains about 0.5) past this
  /// length: the epicardial edge's own rise (at 1 px ExampleData's epicardium moved inwards).
  double brightWidthPx = 1.5;
  double bandMm = 4.0;         ///< with a previous frame: search within this distance of it
  /// Over 0: the first epicardial pass is pulled towards this wall thickness too (the study's
  /// other slices), not only the second towards the first's.
  double expectedWallMm = 0;
  /// The endocardium found is moved to where its ray passes half way between the blood
  /// plateau and the wall's level, within this many pixels (0: the steepest point stays),
  /// when those levels differ by this fraction of the blood/tissue contrast.
  double halfLevelWindowPx = 1.0;
  double halfLevelMinContrast = 0.25;
  /// A closed endocardium's half-level crossing less its bias through the smoothing
  /// (HalfLevelBias.h). For untagged images: in tagged ones the tags the de-tagging leaves at
  /// the edges move it as much again, the other way or the same, which a model without them
  /// does not show.
  bool halfLevelBias = true;
  /// The epicardium's edges weighed on their own scale (its typical edge gains as much as a
  /// full blood/tissue step), not on the blood's: for de-tagged images, whose wall against
  /// lung or liver gained so little on the blood's scale that the path kept the
  /// endocardium's shape at a constant thickness (an oblique apical epicardium 0.5-1 px
  /// inside the truth where the wall is thick). Untagged cine basal epicardia moved 0.1-0.2 px
  /// out with it, so it is off by default and on for tagged slices.
  bool epicardialEdgeScale = false;
  /// False: an apical cap, solid myocardium with no pool to search for; the epicardium is
  /// then the edge out of the tissue around the centre, maxWallMm from it at most.
  bool cavity = true;
};

struct ShortAxisBoundary {
  Contour2D endo;          ///< empty when the slice shows no blood pool (apex)
  Contour2D epi;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero(); ///< ray origin, pixels
  double bloodLevel = 0;   ///< median intensity near the centre
  double wallLevel = 0;    ///< median intensity between the contours
  double threshold = 0;    ///< blood / tissue threshold (Otsu around the centre)
  std::vector<double> rayWallLevels; ///< median intensity between the contours on each ray
  bool apicalCap = false;  ///< an apical cap's disk (ApicalCap.h): no pool, no wall thickness
};

/// `pixelMm`: in-plane pixel size. Throws Error when the centre lies outside the image.
ShortAxisBoundary shortAxisBoundary(const FloatImage& detagged, const Eigen::Vector2d& centre, double pixelMm,
                                    const ShortAxisBoundaryOptions& options = {},
                                    const ShortAxisBoundary* previous = nullptr);

/// Otsu threshold of the pixels of `image` within `radius` pixels of `centre`.
double otsuThreshold(const FloatImage& image, const Eigen::Vector2d& centre, double radius);

} // namespace tagmesh
