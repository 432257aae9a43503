#pragma once
// Tag families estimated from the image spectrum, for studies whose tag prescription is not
// recorded: the strongest peaks of the windowed magnitude spectrum in the band of plausible
// tag spacings. A peak must stand well above the spectrum around it to count as tags, so an
// untagged cine gives no families.
#include "tagmesh/segmentation/GaborFilterBank.h"

#include <vector>

namespace tagmesh {

struct TagSpectrumOptions {
  double minSpacing = 3.0;     ///< pixels
  double maxSpacing = 24.0;    ///< pixels
  double minPeakRatio = 8.0;   ///< peak / median magnitude of its frequency ring
  double secondFamilyRatio = 0.3; ///< second peak at least this fraction of the first
  double minAngleBetween = 30.0;  ///< degrees between the two families' lines
};

struct TagSpectrumEstimate {
  std::vector<TagFamily> families; ///< 0 (untagged), 1 (lines) or 2 (grid)
  std::vector<double> peakRatios;  ///< strength of each family's peak (and of the best rejected one)
};

TagSpectrumEstimate estimateTagFamilies(const FloatImage& image, const TagSpectrumOptions& options = {});

} // namespace tagmesh
