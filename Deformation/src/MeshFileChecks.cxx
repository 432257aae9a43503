#include "MeshFileChecks.h"

#include "tagmesh/segmentation/Error.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace tagmesh::detail {
namespace {

std::string readAll(const fs::path& p)
{
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string upper(std::string s)
{
  for (char& c : s)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> words(const std::string& line)
{
  std::istringstream s(line);
  std::vector<std::string> w;
  for (std::string x; s >> x;)
    w.push_back(x);
  return w;
}

long long count(const std::string& word, const fs::path& path, const std::string& what)
{
  char* end = nullptr;
  const long long n = std::strtoll(word.c_str(), &end, 10);
  if (word.empty() || *end || n < 0 || n > (1ll << 40))
    throw Error(path.string() + ": " + what + " count '" + word + "' is not a valid number");
  return n;
}

std::size_t typeSize(const std::string& type)
{
  const std::string t = upper(type);
  if (t == "CHAR" || t == "UCHAR" || t == "INT8" || t == "UINT8" || t == "BIT")
    return 1;
  if (t == "SHORT" || t == "USHORT" || t == "INT16" || t == "UINT16")
    return 2;
  if (t == "INT" || t == "UINT" || t == "INT32" || t == "UINT32" || t == "FLOAT" || t == "FLOAT32")
    return 4;
  if (t == "DOUBLE" || t == "FLOAT64" || t == "LONG" || t == "ULONG" || t == "VTKTYPEINT64" || t == "VTKTYPEUINT64" ||
      t == "INT64" || t == "UINT64")
    return 8;
  return 0;
}

// A cursor over a legacy VTK file: lines of keywords, then ASCII numbers or binary blocks.
struct Cursor {
  const std::string& buf;
  const fs::path& path;
  bool binary;
  std::size_t pos = 0;

  bool line(std::string& out)
  {
    while (pos < buf.size() && (buf[pos] == '\n' || buf[pos] == '\r' || buf[pos] == ' ' || buf[pos] == '\t'))
      ++pos;
    if (pos >= buf.size())
      return false;
    const std::size_t e = buf.find('\n', pos);
    out = buf.substr(pos, (e == std::string::npos ? buf.size() : e) - pos);
    pos = e == std::string::npos ? buf.size() : e + 1;
    return true;
  }
  // n values of `size` bytes (binary, big-endian) or n numbers (ASCII, each checked); integer
  // values are returned in `ints` when it is given.
  void values(long long n, std::size_t size, const std::string& what, std::vector<long long>* ints = nullptr)
  {
    const std::string cut = path.string() + ": truncated legacy VTK file (the " + what + " section is cut off)";
    if (binary) {
      if (size == 0)
        throw Error(path.string() + ": unknown data type in the " + what + " section");
      if (pos + static_cast<std::size_t>(n) * size > buf.size())
        throw Error(cut);
      if (ints)
        for (long long k = 0; k < n; ++k) {
          long long v = 0;
          for (std::size_t b = 0; b < size; ++b)
            v = (v << 8) | static_cast<unsigned char>(buf[pos + k * size + b]);
          if (size == 4)
            v = static_cast<std::int32_t>(static_cast<std::uint32_t>(v));
          ints->push_back(v);
        }
      pos += static_cast<std::size_t>(n) * size;
      return;
    }
    for (long long k = 0; k < n; ++k) {
      while (pos < buf.size() && std::isspace(static_cast<unsigned char>(buf[pos])))
        ++pos;
      if (pos >= buf.size())
        throw Error(cut);
      const std::size_t start = pos;
      while (pos < buf.size() && !std::isspace(static_cast<unsigned char>(buf[pos])))
        ++pos;
      const std::string t = buf.substr(start, pos - start);
      char* end = nullptr;
      if (ints) {
        const long long v = std::strtoll(t.c_str(), &end, 10);
        if (end == t.c_str() || *end)
          throw Error(path.string() + ": " + what + ": '" + t.substr(0, 20) + "' is not an integer");
        ints->push_back(v);
      } else {
        std::strtod(t.c_str(), &end);
        if (end == t.c_str() || *end)
          throw Error(path.string() + ": " + what + ": '" + t.substr(0, 20) + "' is not a number");
      }
    }
  }
};

// A legacy cell list: `cells` cells in the 4.2 layout (n, then n ids) or 5.1 (offsets and
// connectivity), every id a point.
void checkCells(const fs::path& path, const std::string& kw, long long cells, const std::vector<long long>& offsets,
                const std::vector<long long>& conn, long long points)
{
  auto bad = [&](const std::string& why) { throw Error(path.string() + ": " + kw + ": " + why); };
  if (offsets.empty()) { // 4.2: conn holds n, ids, n, ids, ...
    std::size_t at = 0;
    for (long long c = 0; c < cells; ++c) {
      if (at >= conn.size())
        bad("fewer cells than declared");
      const long long n = conn[at++];
      if (n < 1 || at + static_cast<std::size_t>(n) > conn.size())
        bad("cell " + std::to_string(c) + " has a bad vertex count");
      for (long long k = 0; k < n; ++k, ++at)
        if (conn[at] < 0 || conn[at] >= points)
          bad("cell " + std::to_string(c) + " refers to point " + std::to_string(conn[at]) + " of " +
              std::to_string(points));
    }
    if (at != conn.size())
      bad("the size does not match the cells");
    return;
  }
  if (offsets.front() != 0 || offsets.back() != static_cast<long long>(conn.size()))
    bad("offsets do not span the connectivity");
  for (std::size_t k = 1; k < offsets.size(); ++k)
    if (offsets[k] < offsets[k - 1])
      bad("offsets decrease");
  for (long long id : conn)
    if (id < 0 || id >= points)
      bad("a cell refers to point " + std::to_string(id) + " of " + std::to_string(points));
}

} // namespace

void checkStlComplete(const fs::path& path)
{
  const std::string s = readAll(path);
  // VTK reads a file with any non-ASCII byte as binary, whatever its first word.
  const bool ascii = std::all_of(s.begin(), s.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u < 128 && (u >= 32 || u == '\n' || u == '\r' || u == '\t');
  });
  if (ascii && s.rfind("solid", 0) == 0) {
    if (s.find("endsolid") == std::string::npos)
      throw Error(path.string() + ": truncated STL text file (no 'endsolid')");
    return;
  }
  if (s.size() < 84)
    throw Error(path.string() + ": truncated or not an STL file (" + std::to_string(s.size()) + " bytes)");
  std::uint32_t n = 0;
  for (int k = 0; k < 4; ++k)
    n |= static_cast<std::uint32_t>(static_cast<unsigned char>(s[80 + k])) << (8 * k);
  if (s.size() < 84 + 50ull * n)
    throw Error(path.string() + ": truncated or not an STL file (" + std::to_string(s.size()) + " bytes for " +
                std::to_string(n) + " declared triangles)");
}

void checkLegacyVtkComplete(const fs::path& path)
{
  const std::string buf = readAll(path);
  if (buf.rfind("# vtk DataFile", 0) != 0)
    throw Error(path.string() + ": not a legacy VTK file (no '# vtk DataFile' header)");
  std::size_t p = 0;
  std::string l1, l2, l3;
  auto rawLine = [&](std::string& out) {
    const std::size_t e = buf.find('\n', p);
    if (e == std::string::npos)
      throw Error(path.string() + ": truncated legacy VTK file (header)");
    out = buf.substr(p, e - p);
    p = e + 1;
  };
  rawLine(l1);
  rawLine(l2);
  rawLine(l3);
  const std::string mode = upper(words(l3).empty() ? "" : words(l3)[0]);
  if (mode != "ASCII" && mode != "BINARY")
    throw Error(path.string() + ": legacy VTK file is neither ASCII nor BINARY");
  if (mode == "ASCII" && std::any_of(buf.begin(), buf.end(), [](char ch) {
        const auto u = static_cast<unsigned char>(ch);
        return u == 0 || u >= 128 || (u < 32 && u != '\n' && u != '\r' && u != '\t');
      }))
    throw Error(path.string() + ": an ASCII legacy VTK file holding binary bytes (corrupt)");
  Cursor c{buf, path, mode == "BINARY", p};
  std::string line;
  long long points = -1;
  while (c.line(line)) {
    const auto w = words(line);
    if (w.empty())
      continue;
    const std::string kw = upper(w[0]);
    if (kw == "DATASET") {
      if (w.size() < 2 || upper(w[1]) != "POLYDATA")
        throw Error(path.string() + ": legacy VTK dataset is not POLYDATA");
      continue;
    }
    if (kw == "POINTS") {
      if (w.size() < 3)
        throw Error(path.string() + ": malformed POINTS line");
      points = count(w[1], path, "point");
      c.values(3 * points, typeSize(w[2]), "POINTS");
    } else if (kw == "VERTICES" || kw == "LINES" || kw == "POLYGONS" || kw == "TRIANGLE_STRIPS") {
      if (w.size() < 3 || points < 0)
        throw Error(path.string() + ": malformed " + kw + " line (or cells before POINTS)");
      const long long a = count(w[1], path, kw), b = count(w[2], path, kw);
      const std::size_t save = c.pos;
      std::string next;
      std::vector<long long> offsets, conn;
      if (c.line(next) && upper(words(next).empty() ? "" : words(next)[0]) == "OFFSETS") { // VTK 5.1 layout
        if (a < 1)
          throw Error(path.string() + ": " + kw + ": no offsets");
        c.values(a, typeSize(words(next).size() > 1 ? words(next)[1] : ""), kw + " offsets", &offsets);
        if (!c.line(next) || upper(words(next).empty() ? "" : words(next)[0]) != "CONNECTIVITY")
          throw Error(path.string() + ": truncated legacy VTK file (" + kw + " connectivity missing)");
        c.values(b, typeSize(words(next).size() > 1 ? words(next)[1] : ""), kw + " connectivity", &conn);
        checkCells(path, kw, a - 1, offsets, conn, points);
      } else {
        c.pos = save;
        c.values(b, 4, kw, &conn);
        checkCells(path, kw, a, offsets, conn, points);
      }
    } else if (kw == "POINT_DATA" || kw == "CELL_DATA" || kw == "FIELD" || kw == "METADATA") {
      return; // attributes: VTK's own messages cover those
    } else {
      throw Error(path.string() + ": unexpected legacy VTK keyword '" + w[0].substr(0, 20) + "'");
    }
  }
}

void checkPlyComplete(const fs::path& path)
{
  const std::string buf = readAll(path);
  if (buf.rfind("ply", 0) != 0)
    throw Error(path.string() + ": not a PLY file (no 'ply' magic)");
  const std::size_t end = buf.find("end_header");
  if (end == std::string::npos)
    throw Error(path.string() + ": truncated PLY file (no 'end_header')");
  const std::size_t body = buf.find('\n', end);
  if (body == std::string::npos)
    throw Error(path.string() + ": truncated PLY file (header)");
  std::istringstream header(buf.substr(0, end));
  std::string line, format;
  struct Element {
    std::string name;
    long long n = 0;
    std::size_t bytes = 0;   // minimal bytes per element
    int scalars = 0;         // scalar properties
    int lists = 0;           // list properties
  };
  std::vector<Element> elements;
  std::getline(header, line); // "ply"
  std::vector<std::vector<std::string>> propertyNames;
  while (std::getline(header, line)) {
    const auto w = words(line);
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info")
      continue;
    if (w[0] == "format" && w.size() > 1)
      format = w[1];
    else if (w[0] == "element" && w.size() > 2) {
      elements.push_back({w[1], count(w[2], path, "element " + w[1]), 0});
      propertyNames.emplace_back();
    } else if (w[0] != "property" || elements.empty()) {
      // VTK's PLY reader crashes on header lines it does not expect.
      throw Error(path.string() + ": malformed PLY header line '" + line.substr(0, 60) + "'");
    } else {
      propertyNames.back().push_back(w.back());
      Element& e = elements.back();
      if (w.size() > 4 && w[1] == "list") { // count, then (for faces, at least a triangle of) items
        if (!typeSize(w[2]) || !typeSize(w[3]))
          throw Error(path.string() + ": PLY property '" + line + "' has an unknown type");
        e.bytes += typeSize(w[2]) + (e.name == "face" ? 3 * typeSize(w[3]) : 0);
        ++e.lists;
      } else if (w.size() > 2) {
        if (!typeSize(w[1]))
          throw Error(path.string() + ": PLY property '" + line + "' has an unknown type");
        e.bytes += typeSize(w[1]);
        ++e.scalars;
      } else {
        throw Error(path.string() + ": malformed PLY property line '" + line + "'");
      }
    }
  }
  // What VTK's reader dereferences without checking: a vertex element with x, y, z, and a
  // face element with a vertex_indices (or vertex_index) list.
  bool vertex = false, face = false;
  for (std::size_t k = 0; k < elements.size(); ++k) {
    const auto& names = propertyNames[k];
    auto has = [&](const char* n) { return std::find(names.begin(), names.end(), n) != names.end(); };
    if (elements[k].name == "vertex")
      vertex = has("x") && has("y") && has("z");
    if (elements[k].name == "face")
      face = (has("vertex_indices") || has("vertex_index")) && elements[k].lists >= 1;
  }
  if (!vertex || !face)
    throw Error(path.string() + ": PLY header needs a vertex element (x, y, z) and a face element (vertex_indices)");
  const std::size_t have = buf.size() - (body + 1);
  if (format == "ascii") {
    // Every element line holds its scalars and, for each list, a count and that many items,
    // all numbers (VTK's ASCII PLY parser reads past a short line).
    std::istringstream rest(buf.substr(body + 1));
    long long lineNo = 0;
    for (const Element& e : elements)
      for (long long k = 0; k < e.n; ++k) {
        do {
          if (!std::getline(rest, line))
            throw Error(path.string() + ": truncated PLY file (element " + e.name + " " + std::to_string(k) + " of " +
                        std::to_string(e.n) + " missing)");
          ++lineNo;
        } while (words(line).empty());
        const auto w = words(line);
        for (const std::string& x : w) {
          char* end = nullptr;
          std::strtod(x.c_str(), &end);
          if (end == x.c_str() || *end)
            throw Error(path.string() + ": PLY data line " + std::to_string(lineNo) + ": '" + x + "' is not a number");
        }
        std::size_t need = static_cast<std::size_t>(e.scalars) + static_cast<std::size_t>(e.lists);
        if (e.lists == 1 && w.size() > static_cast<std::size_t>(e.scalars)) // the usual face: count then items
          need += static_cast<std::size_t>(std::max(0.0, std::strtod(w[e.scalars].c_str(), nullptr)));
        if (w.size() < need)
          throw Error(path.string() + ": PLY data line " + std::to_string(lineNo) + " holds " + std::to_string(w.size()) +
                      " numbers, " + std::to_string(need) + " expected");
      }
    return;
  }
  if (format != "binary_little_endian" && format != "binary_big_endian")
    throw Error(path.string() + ": unknown PLY format '" + format + "'");
  std::size_t need = 0;
  for (const Element& e : elements)
    need += static_cast<std::size_t>(e.n) * e.bytes;
  if (have < need)
    throw Error(path.string() + ": truncated PLY file (" + std::to_string(have) + " of at least " +
                std::to_string(need) + " data bytes)");
}

} // namespace tagmesh::detail
