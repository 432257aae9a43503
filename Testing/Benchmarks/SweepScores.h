#pragma once
// The sweep's figures of one segmented study against its phantom truth, over all frames:
// SA myocardium Dice per slice frame (its minimum), LA contour distance, slice frames with
// truth but no result,
// and grid markers paired one to one within a radius (recall, precision, median error,
// identity switches: a result id paired with another truth marker than before).
#include "tagmesh/segmentation/ContourTable.h"
#include "tagmesh/segmentation/MarkerTable.h"

#include <map>
#include <string>
#include <vector>

namespace tagmesh::sweep {

struct SegmentationScores {
  double minSaDice = 1;      ///< NaN when no SA slice frame was compared
  int saCompared = 0, saMissing = 0, laMissing = 0;
  int truthMarkers = 0, resultMarkers = 0, matchedMarkers = 0, identitySwitches = 0;
  double medianErrorPx = 0;  ///< NaN without pairs
  /// LA contours: the median over slice frames of the larger of the endo and epi mean
  /// distances to the truth (pixels); NaN without LA slice frames in both.
  double laDistancePx = 0;
  /// Each SA slice's myocardium Dice: the median over the frames the truth has (a frame
  /// without our contours counts 0).
  std::map<std::string, double> sliceDice;
  double recall() const;
  double precision() const;
};

/// The smallest SA myocardium Dice at `frame` over the slices the truth has there (a slice
/// without our contours counts 0); NaN when the truth has none.
double minSaDiceAt(const std::vector<ContourPoint>& result, const std::vector<ContourPoint>& truth, int frame);

/// The largest distance (mm) between a point of `given` and the point of `result` with the
/// same slice, frame, label and index (infinity when one is missing).
double largestMove(const std::vector<ContourPoint>& given, const std::vector<ContourPoint>& result);

SegmentationScores scoreSegmentation(const std::vector<ContourPoint>& resultContours,
                                     const std::vector<ContourPoint>& truthContours,
                                     const std::vector<MarkerPoint>& resultMarkers,
                                     const std::vector<MarkerPoint>& truthMarkers, double radiusPx);

} // namespace tagmesh::sweep
