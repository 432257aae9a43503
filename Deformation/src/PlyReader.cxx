#include "MeshFileChecks.h"

#include "tagmesh/segmentation/Error.h"

#include <vtkCellArray.h>
#include <vtkPoints.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace tagmesh::detail {
namespace {

struct Property {
  std::string name;
  std::string type;      ///< scalar type, or the item type of a list
  std::string countType; ///< non-empty for a list
};

struct Element {
  std::string name;
  long long count = 0;
  std::vector<Property> properties;
};

int sizeOf(const std::string& t)
{
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8")
    return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16")
    return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32")
    return 4;
  if (t == "double" || t == "float64")
    return 8;
  return 0;
}

// Reads values one at a time from the ASCII tokens or the binary bytes after the header.
struct Source {
  const std::string& data;
  std::size_t pos;
  int format; // 0 ascii, 1 little-endian, 2 big-endian
  const std::filesystem::path& path;

  double next(const std::string& type)
  {
    if (format == 0) {
      while (pos < data.size() && std::strchr(" \t\r\n", data[pos]))
        ++pos;
      const std::size_t start = pos;
      while (pos < data.size() && !std::strchr(" \t\r\n", data[pos]))
        ++pos;
      if (start == pos)
        throw Error(path.string() + ": truncated PLY file (data ends early)");
      const std::string t = data.substr(start, pos - start);
      char* end = nullptr;
      const double v = std::strtod(t.c_str(), &end);
      if (end == t.c_str() || *end)
        throw Error(path.string() + ": PLY data '" + t.substr(0, 20) + "' is not a number");
      return v;
    }
    const int n = sizeOf(type);
    if (pos + n > data.size())
      throw Error(path.string() + ": truncated PLY file (data ends early)");
    unsigned char b[8];
    for (int k = 0; k < n; ++k)
      b[k] = static_cast<unsigned char>(data[pos + (format == 1 ? k : n - 1 - k)]);
    pos += n;
    if (type == "float" || type == "float32") {
      float f;
      std::memcpy(&f, b, 4);
      return f;
    }
    if (type == "double" || type == "float64") {
      double d;
      std::memcpy(&d, b, 8);
      return d;
    }
    std::uint64_t u = 0;
    for (int k = n - 1; k >= 0; --k)
      u = (u << 8) | b[k];
    const bool isSigned = type[0] != 'u';
    if (isSigned && n < 8 && (u >> (8 * n - 1)) & 1)
      return static_cast<double>(static_cast<std::int64_t>(u | (~std::uint64_t(0) << (8 * n))));
    return static_cast<double>(u);
  }
};

} // namespace

vtkSmartPointer<vtkPolyData> readPly(const std::filesystem::path& path)
{
  checkPlyComplete(path); // header, elements and sizes first
  std::ifstream in(path, std::ios::binary);
  const std::string data((std::istreambuf_iterator<char>(in)), {});
  const std::size_t endHeader = data.find("end_header");
  const std::size_t body = data.find('\n', endHeader) + 1;
  std::istringstream header(data.substr(0, endHeader));
  std::vector<Element> elements;
  int format = 0;
  for (std::string line; std::getline(header, line);) {
    std::istringstream s(line);
    std::string kw;
    s >> kw;
    if (kw == "format") {
      std::string f;
      s >> f;
      format = f == "ascii" ? 0 : f == "binary_little_endian" ? 1 : 2;
    } else if (kw == "element") {
      Element e;
      s >> e.name >> e.count;
      elements.push_back(e);
    } else if (kw == "property" && !elements.empty()) {
      Property p;
      std::string t;
      s >> t;
      if (t == "list")
        s >> p.countType >> p.type >> p.name;
      else {
        p.type = t;
        s >> p.name;
      }
      elements.back().properties.push_back(p);
    }
  }
  Source src{data, body, format, path};
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  std::vector<std::vector<vtkIdType>> faces;
  for (const Element& e : elements)
    for (long long k = 0; k < e.count; ++k) {
      double xyz[3] = {0, 0, 0};
      std::vector<vtkIdType> ids;
      for (const Property& p : e.properties) {
        if (p.countType.empty()) {
          const double v = src.next(p.type);
          if (e.name == "vertex" && (p.name == "x" || p.name == "y" || p.name == "z"))
            xyz[p.name[0] - 'x'] = v;
          continue;
        }
        const double n = src.next(p.countType);
        if (!(n >= 0 && n <= 1024) || n != static_cast<long long>(n))
          throw Error(path.string() + ": PLY " + e.name + " " + std::to_string(k) + ": list length " +
                      std::to_string(n) + " is not a count");
        for (long long j = 0; j < static_cast<long long>(n); ++j) {
          const double id = src.next(p.type);
          if (e.name == "face" && (p.name == "vertex_indices" || p.name == "vertex_index"))
            ids.push_back(static_cast<vtkIdType>(id));
        }
      }
      if (e.name == "vertex")
        points->InsertNextPoint(xyz);
      else if (e.name == "face")
        faces.push_back(std::move(ids));
    }
  for (std::size_t f = 0; f < faces.size(); ++f) {
    for (vtkIdType id : faces[f])
      if (id < 0 || id >= points->GetNumberOfPoints())
        throw Error(path.string() + ": PLY face " + std::to_string(f) + " refers to vertex " + std::to_string(id) +
                    " of " + std::to_string(points->GetNumberOfPoints()));
    polys->InsertNextCell(static_cast<vtkIdType>(faces[f].size()), faces[f].data());
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(polys);
  return out;
}

} // namespace tagmesh::detail
