#include "SliceConfidenceJson.h"

#include <algorithm>
#include <cstdio>

namespace tagmesh::app {

nlohmann::json confidenceJson(const SliceConfidence& c)
{
  return {{"value", c.value()},          {"contrast", c.contrast}, {"shape", c.shape},
          {"centre_line", c.centreLine}, {"neighbours", c.neighbours}, {"temporal", c.temporal},
          {"unsure", c.value() < kLowConfidence}};
}

nlohmann::json unsureSlicesJson(const StudySegmentation& seg)
{
  std::vector<const SliceSegmentationReport*> unsure;
  for (const auto& r : seg.slices)
    if (r.confidence && r.confidence->value() < kLowConfidence)
      unsure.push_back(&r);
  std::stable_sort(unsure.begin(), unsure.end(), [](const auto* a, const auto* b) {
    return a->confidence->value() < b->confidence->value();
  });
  nlohmann::json out = nlohmann::json::array();
  for (const auto* r : unsure)
    out.push_back({{"name", r->name}, {"confidence", r->confidence->value()}, {"weakest", r->confidence->weakest()}});
  return out;
}

std::string unsureSlicesText(const nlohmann::json& unsure)
{
  std::string s;
  for (const auto& u : unsure) {
    char value[16];
    std::snprintf(value, sizeof value, "%.2f", u["confidence"].get<double>());
    s += (s.empty() ? "" : ", ") + u["name"].get<std::string>() + " (" + value + ", " +
         u["weakest"].get<std::string>() + ")";
  }
  return s;
}

} // namespace tagmesh::app
