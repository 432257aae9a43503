#include "tagmesh/segmentation/PointSetVtp.h"

#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/OutputStage.h"

namespace tagmesh {

void writePointSetVtp(const std::filesystem::path& path, const std::vector<Eigen::Vector3d>& points,
                      const std::vector<IntPointArray>& arrays)
{
  const std::size_t n = points.size();
  std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                  "<PolyData>\n<Piece NumberOfPoints=\"" + std::to_string(n) + "\" NumberOfVerts=\"" +
                  std::to_string(n) + "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  s += "<PointData>\n";
  for (const IntPointArray& a : arrays) {
    if (a.values.size() != n)
      throw Error(path.string() + ": point array " + a.name + " has " + std::to_string(a.values.size()) +
                  " values for " + std::to_string(n) + " points");
    s += "<DataArray type=\"Int64\" Name=\"" + a.name + "\" format=\"ascii\">\n";
    for (long v : a.values)
      s += std::to_string(v) + "\n";
    s += "</DataArray>\n";
  }
  s += "</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& p : points)
    s += formatNumber(p.x()) + " " + formatNumber(p.y()) + " " + formatNumber(p.z()) + "\n";
  s += "</DataArray>\n</Points>\n<Verts>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k)
    s += std::to_string(k) + "\n";
  s += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k)
    s += std::to_string(k + 1) + "\n";
  s += "</DataArray>\n</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  writeFileAtomically(path, s);
}

} // namespace tagmesh
