#include "tagmesh/segmentation/LandmarkTable.h"

#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"

#include <set>

namespace tagmesh {

std::vector<LandmarkPair> readLandmarks(const std::filesystem::path& path)
{
  const CsvTable t = CsvTable::read(path);
  const std::size_t cid = t.column("id"), cmx = t.column("model_x"), cmy = t.column("model_y"),
                    cmz = t.column("model_z"), cix = t.column("image_x"), ciy = t.column("image_y"),
                    ciz = t.column("image_z");
  const bool hasLabel = t.hasColumn("label"), hasSlice = t.hasColumn("slice");
  const bool bary = t.hasColumn("triangle") && t.hasColumn("bary_u") && t.hasColumn("bary_v");
  std::vector<LandmarkPair> out;
  std::set<long> ids;
  for (std::size_t r = 0; r < t.rowCount(); ++r) {
    LandmarkPair p;
    p.id = t.integer(r, cid);
    if (!ids.insert(p.id).second)
      throw Error(path.string() + ": row " + std::to_string(r + 1) + ": duplicate landmark id " + std::to_string(p.id));
    if (hasLabel)
      p.label = t.text(r, t.column("label"));
    if (hasSlice)
      p.slice = t.text(r, t.column("slice"));
    p.model = {t.number(r, cmx), t.number(r, cmy), t.number(r, cmz)};
    p.image = {t.number(r, cix), t.number(r, ciy), t.number(r, ciz)};
    if (t.hasColumn("index"))
      p.index = t.smallInteger(r, t.column("index"));
    if (bary) {
      p.triangle = t.smallInteger(r, t.column("triangle"));
      if (p.triangle < -1)
        throw Error(path.string() + ": row " + std::to_string(r + 1) + ", column 'triangle': " +
                    std::to_string(p.triangle) + " is not a triangle id (-1: embed at the closest point)");
      p.u = t.number(r, t.column("bary_u"));
      p.v = t.number(r, t.column("bary_v"));
    }
    if (t.hasColumn("weight"))
      p.weight = t.weight(r, t.column("weight"));
    out.push_back(p);
  }
  if (out.empty())
    throw Error(path.string() + ": no landmark pairs");
  return out;
}

void writeLandmarks(const std::vector<LandmarkPair>& pairs, const std::filesystem::path& path)
{
  CsvTable t({"id", "label", "slice", "model_x", "model_y", "model_z", "image_x", "image_y", "image_z", "triangle",
              "bary_u", "bary_v", "index", "weight"});
  for (const auto& p : pairs)
    t.addRow({std::to_string(p.id), p.label, p.slice, formatNumber(p.model[0]), formatNumber(p.model[1]),
              formatNumber(p.model[2]), formatNumber(p.image[0]), formatNumber(p.image[1]), formatNumber(p.image[2]),
              std::to_string(p.triangle), formatNumber(p.u, 9), formatNumber(p.v, 9), std::to_string(p.index),
              formatNumber(p.weight, 4)});
  t.write(path);
}

} // namespace tagmesh
