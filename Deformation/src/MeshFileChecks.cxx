#include "MeshFileChecks.h"

#include "tagmesh/segmentation/Error.h"

#include <vtkCellArray.h>
#include <vtkPoints.h>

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
    // VTK's reader reads words, not lines: anything more on a section's line would be taken
    // as its data (and a cell list read that way crashes it), so each line has its words only.
    if (kw == "DATASET") {
      if (w.size() != 2 || upper(w[1]) != "POLYDATA")
        throw Error(path.string() + ": legacy VTK dataset is not POLYDATA");
      continue;
    }
    if (kw == "POINTS") {
      if (w.size() != 3)
        throw Error(path.string() + ": malformed POINTS line (expected POINTS n type)");
      points = count(w[1], path, "point");
      c.values(3 * points, typeSize(w[2]), "POINTS");
    } else if (kw == "VERTICES" || kw == "LINES" || kw == "POLYGONS" || kw == "TRIANGLE_STRIPS") {
      if (w.size() != 3 || points < 0)
        throw Error(path.string() + ": malformed " + kw + " line (expected " + kw + " n size, after POINTS)");
      const long long a = count(w[1], path, kw), b = count(w[2], path, kw);
      const std::size_t save = c.pos;
      std::string next;
      std::vector<long long> offsets, conn;
      std::vector<std::string> nw;
      if (c.line(next) && !(nw = words(next)).empty() && upper(nw[0]) == "OFFSETS") { // VTK 5.1 layout
        if (a < 1)
          throw Error(path.string() + ": " + kw + ": no offsets");
        if (nw.size() != 2)
          throw Error(path.string() + ": " + kw + ": malformed OFFSETS line (expected OFFSETS type)");
        c.values(a, typeSize(nw[1]), kw + " offsets", &offsets);
        if (!c.line(next) || (nw = words(next)).empty() || upper(nw[0]) != "CONNECTIVITY")
          throw Error(path.string() + ": truncated legacy VTK file (" + kw + " connectivity missing)");
        if (nw.size() != 2)
          throw Error(path.string() + ": " + kw + ": malformed CONNECTIVITY line (expected CONNECTIVITY type)");
        c.values(b, typeSize(nw[1]), kw + " connectivity", &conn);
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

vtkSmartPointer<vtkPolyData> polyDataOf(vtkPoints* points, const std::vector<std::vector<long long>>& faces,
                                        const fs::path& path, const std::string& format, int firstIndex)
{
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  std::vector<vtkIdType> ids;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    ids.clear();
    for (long long i : faces[f]) {
      if (i < 0 || i >= points->GetNumberOfPoints())
        throw Error(path.string() + ": " + format + " face " + std::to_string(f + 1) + " refers to vertex " +
                    std::to_string(i + firstIndex) + " of " + std::to_string(points->GetNumberOfPoints()));
      ids.push_back(static_cast<vtkIdType>(i));
    }
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(polys);
  return out;
}

} // namespace tagmesh::detail
