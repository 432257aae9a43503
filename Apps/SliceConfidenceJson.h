#pragma once
// How sure the segmentation is of each slice, as written to segmentation.json and
// summary.json and shown in the report.
#include "tagmesh/segmentation/SegmentStudy.h"

#include <nlohmann/json.hpp>

#include <string>

namespace tagmesh::app {

/// {"value", "contrast", "shape", "centre_line", "neighbours", "temporal", "unsure"}.
nlohmann::json confidenceJson(const SliceConfidence& c);

/// The slices whose confidence is low, least sure first: [{"name", "confidence", "weakest"}].
nlohmann::json unsureSlicesJson(const StudySegmentation& seg);

/// "SA01 (0.31, shape), SA07 (0.12, temporal)", or "" when every slice is sure.
std::string unsureSlicesText(const nlohmann::json& unsure);

} // namespace tagmesh::app
