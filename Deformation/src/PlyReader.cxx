#include "MeshFileChecks.h"

#include "tagmesh/segmentation/Error.h"

#include <vtkCellArray.h>
#include <vtkPoints.h>

#include <algorithm>
#include <cmath>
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
  bool has(const char* n) const
  {
    return std::any_of(properties.begin(), properties.end(), [&](const Property& p) { return p.name == n; });
  }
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

// Values one at a time: ASCII one element per line (a short line is an error, not a read into
// the next one), binary from the bytes after the header.
struct Source {
  const std::string& data;
  std::size_t pos;
  int format; // 0 ascii, 1 little-endian, 2 big-endian
  const std::filesystem::path& path;
  std::vector<std::string> tokens; // ASCII: the current element's line
  std::size_t token = 0;
  long long lineNo = 0;

  void startElement(const Element& e, long long k)
  {
    if (format != 0)
      return;
    tokens.clear();
    token = 0;
    while (tokens.empty()) {
      if (pos >= data.size())
        throw Error(path.string() + ": truncated PLY file (element " + e.name + " " + std::to_string(k) + " of " +
                    std::to_string(e.count) + " missing)");
      std::size_t end = data.find('\n', pos);
      if (end == std::string::npos)
        end = data.size();
      std::istringstream s(data.substr(pos, end - pos));
      for (std::string t; s >> t;)
        tokens.push_back(t);
      pos = end + 1;
      ++lineNo;
    }
  }

  double next(const std::string& type)
  {
    if (format == 0) {
      if (token >= tokens.size())
        throw Error(path.string() + ": PLY data line " + std::to_string(lineNo) + " holds " +
                    std::to_string(tokens.size()) + " numbers, more expected");
      const std::string& t = tokens[token++];
      char* end = nullptr;
      const double v = std::strtod(t.c_str(), &end);
      if (end == t.c_str() || *end)
        throw Error(path.string() + ": PLY data line " + std::to_string(lineNo) + ": '" + t.substr(0, 20) +
                    "' is not a number");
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

long long elementCount(const std::string& word, const std::filesystem::path& path)
{
  char* end = nullptr;
  const long long n = std::strtoll(word.c_str(), &end, 10);
  if (word.empty() || *end || n < 0 || n > (1ll << 40))
    throw Error(path.string() + ": PLY element count '" + word + "' is not a valid number");
  return n;
}

} // namespace

vtkSmartPointer<vtkPolyData> readPly(const std::filesystem::path& path)
{
  std::ifstream in(path, std::ios::binary);
  const std::string data((std::istreambuf_iterator<char>(in)), {});
  if (data.rfind("ply", 0) != 0)
    throw Error(path.string() + ": not a PLY file (no 'ply' magic)");
  const std::size_t endHeader = data.find("end_header");
  if (endHeader == std::string::npos)
    throw Error(path.string() + ": truncated PLY file (no 'end_header')");
  const std::size_t body = data.find('\n', endHeader);
  if (body == std::string::npos)
    throw Error(path.string() + ": truncated PLY file (header)");
  // The header, strictly: every line known, every type known.
  std::istringstream header(data.substr(0, endHeader));
  std::vector<Element> elements;
  int format = -1;
  std::string line;
  std::getline(header, line); // "ply"
  while (std::getline(header, line)) {
    std::istringstream s(line);
    std::vector<std::string> w;
    for (std::string t; s >> t;)
      w.push_back(t);
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info")
      continue;
    if (w[0] == "format" && w.size() > 1) {
      format = w[1] == "ascii" ? 0 : w[1] == "binary_little_endian" ? 1 : w[1] == "binary_big_endian" ? 2 : -1;
      if (format < 0)
        throw Error(path.string() + ": unknown PLY format '" + w[1] + "'");
    } else if (w[0] == "element" && w.size() > 2) {
      elements.push_back({w[1], elementCount(w[2], path), {}});
    } else if (w[0] == "property" && !elements.empty() && w.size() > 4 && w[1] == "list") {
      if (!sizeOf(w[2]) || !sizeOf(w[3]))
        throw Error(path.string() + ": PLY property '" + line + "' has an unknown type");
      elements.back().properties.push_back({w[4], w[3], w[2]});
    } else if (w[0] == "property" && !elements.empty() && w.size() > 2 && w[1] != "list") {
      if (!sizeOf(w[1]))
        throw Error(path.string() + ": PLY property '" + line + "' has an unknown type");
      elements.back().properties.push_back({w[2], w[1], ""});
    } else {
      throw Error(path.string() + ": malformed PLY header line '" + line.substr(0, 60) + "'");
    }
  }
  if (format < 0)
    throw Error(path.string() + ": PLY header without a format line");
  const bool vertex = std::any_of(elements.begin(), elements.end(), [](const Element& e) {
    return e.name == "vertex" && e.has("x") && e.has("y") && e.has("z");
  });
  const bool face = std::any_of(elements.begin(), elements.end(), [](const Element& e) {
    return e.name == "face" && (e.has("vertex_indices") || e.has("vertex_index"));
  });
  if (!vertex || !face)
    throw Error(path.string() + ": PLY header needs a vertex element (x, y, z) and a face element (vertex_indices)");

  Source src{data, body + 1, format, path, {}};
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble(); // coordinates as read, not rounded to float
  std::vector<std::vector<long long>> faces;
  for (const Element& e : elements)
    for (long long k = 0; k < e.count; ++k) {
      src.startElement(e, k);
      double xyz[3] = {0, 0, 0};
      std::vector<long long> ids;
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
          if (e.name != "face" || (p.name != "vertex_indices" && p.name != "vertex_index"))
            continue;
          // A float list type can hold anything: only whole numbers a long long holds are ids.
          if (!(std::abs(id) < 9e15) || id != std::floor(id))
            throw Error(path.string() + ": PLY face " + std::to_string(k) + ": vertex index " + std::to_string(id) +
                        " is not a whole number");
          ids.push_back(static_cast<long long>(id));
        }
      }
      if (e.name == "vertex")
        points->InsertNextPoint(xyz);
      else if (e.name == "face")
        faces.push_back(std::move(ids));
    }
  return polyDataOf(points, faces, path, "PLY", 0);
}

} // namespace tagmesh::detail
