#pragma once
// Agreement of a segmentation with a reference (the phantom's truth, or contours and markers
// drawn by hand): myocardium Dice and mean contour distance per slice frame, and marker
// recall, precision and localisation error. Distances in pixels of the slice (u, v columns).
#include "tagmesh/segmentation/ContourTable.h"
#include "tagmesh/segmentation/MarkerTable.h"

#include <string>
#include <vector>

namespace tagmesh {

struct ContourAgreement {
  std::string slice;
  int frame = 0;
  bool inReference = false, inResult = false; ///< which side has contours for this slice frame
  double dice = 0;                            ///< myocardium (inside epi, outside endo)
  double endoDistance = 0, epiDistance = 0;   ///< symmetric mean point-to-curve distance
};

/// One entry per slice frame present in either table. Closed contours (the ends meet within
/// two spacings) are filled for Dice; open ones (long axis) count for distance only.
std::vector<ContourAgreement> compareContours(const std::vector<ContourPoint>& result,
                                              const std::vector<ContourPoint>& reference);

struct MarkerAgreement {
  std::string slice;
  int frame = 0;
  int reference = 0, result = 0, matched = 0;
  std::vector<double> errors; ///< pixel distance of each matched pair
};

/// Markers of kind `kind` paired one to one, nearest first, within `radius` pixels.
std::vector<MarkerAgreement> compareMarkers(const std::vector<MarkerPoint>& result,
                                            const std::vector<MarkerPoint>& reference, double radius,
                                            const std::string& kind = "grid");

} // namespace tagmesh
