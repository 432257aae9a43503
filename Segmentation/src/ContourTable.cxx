#include "tagmesh/segmentation/ContourTable.h"

#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"

#include <algorithm>

namespace tagmesh {

std::vector<ContourPoint> readContours(const std::filesystem::path& path)
{
  const CsvTable t = CsvTable::read(path);
  const std::size_t cs = t.column("slice"), cf = t.column("frame"), cl = t.column("label"), ci = t.column("index"),
                    cx = t.column("x"), cy = t.column("y"), cz = t.column("z");
  const bool pixel = t.hasColumn("u") && t.hasColumn("v");
  const std::size_t cu = pixel ? t.column("u") : 0, cv = pixel ? t.column("v") : 0;
  const bool weighted = t.hasColumn("weight");
  std::vector<ContourPoint> out;
  out.reserve(t.rowCount());
  for (std::size_t r = 0; r < t.rowCount(); ++r) {
    ContourPoint p;
    p.slice = t.text(r, cs);
    p.frame = t.smallInteger(r, cf);
    if (p.frame < 0)
      throw Error(path.string() + ": row " + std::to_string(r + 1) + ", column 'frame': " + std::to_string(p.frame) +
                  " is negative");
    p.label = t.text(r, cl);
    if (p.label != "endo" && p.label != "epi")
      throw Error(path.string() + ": row " + std::to_string(r + 1) + ", column 'label': expected endo or epi, found '" +
                  p.label + "'");
    p.index = t.smallInteger(r, ci);
    p.x = {t.number(r, cx), t.number(r, cy), t.number(r, cz)};
    if (pixel) {
      p.u = t.number(r, cu);
      p.v = t.number(r, cv);
    }
    if (weighted)
      p.weight = t.weight(r, t.column("weight"));
    out.push_back(std::move(p));
  }
  return out;
}

void writeContours(const std::vector<ContourPoint>& points, const std::filesystem::path& path)
{
  // The weight column only when some point has a weight of its own (tables stay as they were).
  const bool weighted = std::any_of(points.begin(), points.end(), [](const ContourPoint& p) { return p.weight != 1; });
  std::vector<std::string> header = {"slice", "frame", "label", "index", "x", "y", "z", "u", "v"};
  if (weighted)
    header.push_back("weight");
  CsvTable t(header);
  for (const auto& p : points) {
    std::vector<std::string> row = {p.slice, std::to_string(p.frame), p.label, std::to_string(p.index),
                                    formatNumber(p.x[0], 4), formatNumber(p.x[1], 4), formatNumber(p.x[2], 4),
                                    formatNumber(p.u, 3), formatNumber(p.v, 3)};
    if (weighted)
      row.push_back(formatNumber(p.weight, 4));
    t.addRow(row);
  }
  t.write(path);
}

} // namespace tagmesh
