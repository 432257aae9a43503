#pragma once
// report.html: one self-contained page (images inlined as data URIs, no network) with the
// numbers of a fit's summary, its stage times, the slices with their contours and markers,
// the fitted mesh from three views and the radius-ratio histogram against the TPS baseline.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace tagmesh::app {

struct ReportImage {
  std::string caption;
  std::filesystem::path png;
};

struct ReportContent {
  nlohmann::json summary;
  std::vector<ReportImage> views;     ///< the fitted mesh
  std::string viewsNote;              ///< why there are no views, when there are none
  std::vector<ReportImage> histogram; ///< radius ratio, fitted vs TPS
  std::vector<ReportImage> slices;    ///< slice pictures
};

/// Writes the page atomically. Throws Error when an image cannot be read.
void writeHtmlReport(const ReportContent& content, const std::filesystem::path& html);

} // namespace tagmesh::app
