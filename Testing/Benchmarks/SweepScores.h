#pragma once
// The sweep's figures of one segmented study against its phantom truth, over all frames:
// SA myocardium Dice per slice frame (its minimum), slice frames with truth but no result,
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
  /// Each SA slice's myocardium Dice: the median over the frames the truth has (a frame
  /// without our contours counts 0).
  std::map<std::string, double> sliceDice;
  double recall() const;
  double precision() const;
};

SegmentationScores scoreSegmentation(const std::vector<ContourPoint>& resultContours,
                                     const std::vector<ContourPoint>& truthContours,
                                     const std::vector<MarkerPoint>& resultMarkers,
                                     const std::vector<MarkerPoint>& truthMarkers, double radiusPx);

} // namespace tagmesh::sweep
