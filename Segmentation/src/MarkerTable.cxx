#include "tagmesh/segmentation/MarkerTable.h"

#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/PointSetVtp.h"

namespace tagmesh {

std::vector<MarkerPoint> readMarkers(const std::filesystem::path& path)
{
  const CsvTable t = CsvTable::read(path);
  const std::size_t cid = t.column("id"), cs = t.column("slice"), cf = t.column("frame"), ci = t.column("i"),
                    cj = t.column("j"), ck = t.column("kind"), cx = t.column("x"), cy = t.column("y"),
                    cz = t.column("z");
  const bool pixel = t.hasColumn("u") && t.hasColumn("v");
  const std::size_t cu = pixel ? t.column("u") : 0, cv = pixel ? t.column("v") : 0;
  std::vector<MarkerPoint> out;
  out.reserve(t.rowCount());
  for (std::size_t r = 0; r < t.rowCount(); ++r) {
    MarkerPoint m;
    m.id = t.integer(r, cid);
    m.slice = t.text(r, cs);
    m.frame = t.smallInteger(r, cf);
    m.i = t.smallInteger(r, ci);
    m.j = t.smallInteger(r, cj);
    m.kind = t.text(r, ck);
    if (m.kind != "grid" && m.kind != "endo" && m.kind != "epi")
      throw Error(path.string() + ": row " + std::to_string(r + 1) +
                  ", column 'kind': expected grid, endo or epi, found '" + m.kind + "'");
    m.x = {t.number(r, cx), t.number(r, cy), t.number(r, cz)};
    if (pixel) {
      m.u = t.number(r, cu);
      m.v = t.number(r, cv);
    }
    out.push_back(std::move(m));
  }
  return out;
}

void writeMarkers(const std::vector<MarkerPoint>& markers, const std::filesystem::path& path)
{
  CsvTable t({"id", "slice", "frame", "i", "j", "kind", "x", "y", "z", "u", "v"});
  for (const auto& m : markers)
    t.addRow({std::to_string(m.id), m.slice, std::to_string(m.frame), std::to_string(m.i), std::to_string(m.j), m.kind,
              formatNumber(m.x[0], 4), formatNumber(m.x[1], 4), formatNumber(m.x[2], 4), formatNumber(m.u, 3),
              formatNumber(m.v, 3)});
  t.write(path);
}

void writeMarkersVtp(const std::vector<MarkerPoint>& markers, const std::filesystem::path& path)
{
  std::vector<Eigen::Vector3d> points;
  std::vector<IntPointArray> arrays{{"id", {}}, {"frame", {}}, {"i", {}}, {"j", {}}, {"kind", {}}};
  for (const auto& m : markers) {
    points.push_back(m.x);
    arrays[0].values.push_back(m.id);
    arrays[1].values.push_back(m.frame);
    arrays[2].values.push_back(m.i);
    arrays[3].values.push_back(m.j);
    arrays[4].values.push_back(m.kind == "grid" ? 0 : (m.kind == "endo" ? 1 : 2));
  }
  writePointSetVtp(path, points, arrays);
}

} // namespace tagmesh
