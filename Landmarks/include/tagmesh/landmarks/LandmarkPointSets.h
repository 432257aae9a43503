#pragma once
// Paired landmarks as two .vtp point sets with matching ids: the image points and the model
// points. Point arrays: id, label (0 SA/endo, 1 SA/epi, 2 LA/endo, 3 LA/epi, 4 LA/apex,
// -1 other), slice (order of first appearance), index along the contour.
#include "tagmesh/segmentation/LandmarkTable.h"

#include <filesystem>
#include <vector>

namespace tagmesh {

/// Numeric code of a landmark label for the point sets.
int landmarkLabelCode(const std::string& label);

void writeLandmarkPointSets(const std::vector<LandmarkPair>& pairs, const std::filesystem::path& imagePath,
                            const std::filesystem::path& modelPath);

} // namespace tagmesh
