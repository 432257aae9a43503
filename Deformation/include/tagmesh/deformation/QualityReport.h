#pragma once
// Radius-ratio histograms as files: a CSV table and a PNG bar chart, one series per mesh
// (e.g. the fitted surface against the TPS baseline, as in the original method's figure).
#include "tagmesh/deformation/TriangleQuality.h"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace tagmesh {

using QualitySeries = std::vector<std::pair<std::string, Eigen::VectorXd>>; ///< (name, radius ratios)

/// bin_low,bin_high,<name>...: triangle counts per bin over [0, 1].
void writeQualityHistogramCsv(const QualitySeries& series, int bins, const std::filesystem::path& path);
/// Bars of the fraction of triangles per bin, one colour per series, with a legend.
void writeQualityHistogramPng(const QualitySeries& series, int bins, const std::filesystem::path& path);

} // namespace tagmesh
