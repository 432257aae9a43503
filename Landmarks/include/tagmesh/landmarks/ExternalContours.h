#pragma once
// Contours drawn by other tools: a CSV or TSV table of 3D points in patient mm with a header
// row. Which columns hold x, y, z, the slice id, the contour label (and optionally the frame,
// the order along the contour and each point's weight), and which label values mean endocardium and epicardium,
// is given by a mapping: options, or a small JSON file (docs/formats.md). The defaults read
// TagMesh's own contours.csv.
#include "tagmesh/segmentation/ContourTable.h"
#include "tagmesh/segmentation/StudyManifest.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace tagmesh {

struct ContourColumns {
  std::string x = "x", y = "y", z = "z";
  std::string slice = "slice", label = "label";
  std::string frame = "frame";  ///< optional column: absent means frame 0
  std::string index = "index";  ///< optional column: absent means the file's row order
  std::string weight = "weight"; ///< optional column: each point's weight in the fit (absent: 1)
  std::map<std::string, std::string> labels;     ///< file value -> "endo" / "epi"; values not listed must be endo/epi
  std::map<std::string, SliceRole> roles;        ///< slice id -> SA / LA, where the planes should not decide

  /// The column name of field x, y, z, slice, label, frame, index or weight; null for another name.
  std::string* field(const std::string& name);
};

/// The mapping in `path`: {"columns": {"x": ..., "slice": ..., ...}, "labels": {"LV Endo":
/// "endo", ...}, "roles": {"S3": "SA", ...}}; every key optional. Throws Error naming the key.
ContourColumns readContourColumns(const std::filesystem::path& path);

/// Points of the table at `path` under `columns`. Throws Error naming the file, row and
/// column for a missing column, a non-numeric coordinate, an unknown label value or a weight
/// that is not a positive number of at most 1000.
std::vector<ContourPoint> readExternalContours(const std::filesystem::path& path, const ContourColumns& columns = {});

} // namespace tagmesh
