#include "tagmesh/segmentation/SlicePoints.h"

#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"

#include <set>

namespace tagmesh {

std::vector<SlicePoint> readSlicePoints(const std::filesystem::path& path)
{
  const CsvTable t = CsvTable::read(path);
  const std::size_t cs = t.column("slice"), cx = t.column("x"), cy = t.column("y"), cz = t.column("z");
  std::vector<SlicePoint> out;
  std::set<std::string> seen;
  for (std::size_t r = 0; r < t.rowCount(); ++r) {
    SlicePoint p;
    p.slice = t.text(r, cs);
    p.x = {t.number(r, cx), t.number(r, cy), t.number(r, cz)};
    if (!seen.insert(p.slice).second)
      throw Error(path.string() + ": row " + std::to_string(r + 1) + ": slice '" + p.slice +
                  "' has a point already (one point per slice)");
    out.push_back(p);
  }
  return out;
}

} // namespace tagmesh
