#pragma once
// A picture of one slice frame with contours and markers drawn on it (PNG, via OpenCV),
// for reports and for checking a segmentation by eye.
#include "tagmesh/segmentation/ContourTable.h"
#include "tagmesh/segmentation/MarkerTable.h"
#include "tagmesh/segmentation/SliceImage.h"

#include <filesystem>
#include <string>
#include <vector>

namespace tagmesh {

struct OverlayOptions {
  int scale = 3;              ///< output pixels per image pixel
  std::string title;          ///< drawn in the top-left corner
};

/// Draws the contour points (endo red, epi green, joined in index order; closed when the
/// contour ends next to its start) and markers (yellow crosses) of `sliceName`/`frame` and
/// writes a PNG. Points are placed by their patient coordinates projected on the slice.
void writeSliceOverlay(const SliceImage& image, int frame, const std::string& sliceName,
                       const std::vector<ContourPoint>& contours, const std::vector<MarkerPoint>& markers,
                       const std::filesystem::path& png, const OverlayOptions& options = {});

} // namespace tagmesh
