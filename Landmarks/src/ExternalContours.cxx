#include "tagmesh/landmarks/ExternalContours.h"

#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"

#include <nlohmann/json.hpp>

#include <fstream>

namespace tagmesh {

std::string* ContourColumns::field(const std::string& name)
{
  return name == "x" ? &x : name == "y" ? &y : name == "z" ? &z : name == "slice" ? &slice : name == "label" ? &label
       : name == "frame" ? &frame : name == "index" ? &index : name == "weight" ? &weight : nullptr;
}

ContourColumns readContourColumns(const std::filesystem::path& path)
{
  std::ifstream in(path);
  if (!in)
    throw Error(path.string() + ": cannot open the contour column mapping");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw Error(path.string() + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  if (!j.is_object())
    throw Error(path.string() + ": expected a JSON object with columns, labels, roles");
  ContourColumns c;
  for (const auto& [key, value] : j.items()) {
    if (key != "columns" && key != "labels" && key != "roles")
      throw Error(path.string() + ": unknown key '" + key + "' (expected columns, labels, roles)");
    if (!value.is_object())
      throw Error(path.string() + ": '" + key + "' must be an object");
  }
  auto text = [&](const std::string& where, const nlohmann::json& v) {
    if (!v.is_string())
      throw Error(path.string() + ": " + where + " must be a string");
    return v.get<std::string>();
  };
  if (j.contains("columns"))
    for (const auto& [key, value] : j["columns"].items()) {
      std::string* field = c.field(key);
      if (!field)
        throw Error(path.string() + ": columns: unknown field '" + key + "' (x, y, z, slice, label, frame, index, weight)");
      *field = text("columns." + key, value);
    }
  if (j.contains("labels"))
    for (const auto& [key, value] : j["labels"].items()) {
      const std::string l = text("labels." + key, value);
      if (l != "endo" && l != "epi")
        throw Error(path.string() + ": labels." + key + " is '" + l + "' (expected endo or epi)");
      c.labels[key] = l;
    }
  if (j.contains("roles"))
    for (const auto& [key, value] : j["roles"].items())
      c.roles[key] = parseSliceRole(text("roles." + key, value), path.string() + ": roles." + key);
  return c;
}

std::vector<ContourPoint> readExternalContours(const std::filesystem::path& path, const ContourColumns& c)
{
  const CsvTable t = CsvTable::read(path);
  const std::size_t cx = t.column(c.x), cy = t.column(c.y), cz = t.column(c.z), cs = t.column(c.slice),
                    cl = t.column(c.label);
  const bool hasFrame = t.hasColumn(c.frame), hasIndex = t.hasColumn(c.index), hasWeight = t.hasColumn(c.weight);
  std::vector<ContourPoint> out;
  for (std::size_t r = 0; r < t.rowCount(); ++r) {
    ContourPoint p;
    p.slice = t.text(r, cs);
    const std::string& raw = t.text(r, cl);
    const auto it = c.labels.find(raw);
    p.label = it != c.labels.end() ? it->second : raw;
    if (p.label != "endo" && p.label != "epi")
      throw Error(path.string() + ": line " + std::to_string(r + 2) + ": column " + c.label + " has '" + raw +
                  "', which maps to neither endo nor epi (give a label mapping)");
    p.x = {t.number(r, cx), t.number(r, cy), t.number(r, cz)};
    p.frame = hasFrame ? t.smallInteger(r, t.column(c.frame)) : 0;
    if (p.frame < 0)
      throw Error(path.string() + ": row " + std::to_string(r + 1) + ", column '" + c.frame + "': frame " +
                  std::to_string(p.frame) + " is negative");
    p.index = hasIndex ? t.smallInteger(r, t.column(c.index)) : static_cast<int>(r);
    if (hasWeight)
      p.weight = t.weight(r, t.column(c.weight));
    out.push_back(p);
  }
  if (out.empty())
    throw Error(path.string() + ": no contour points");
  return out;
}

} // namespace tagmesh
