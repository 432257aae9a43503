#include "MeshFileChecks.h"

#include "tagmesh/segmentation/Error.h"

#include <vtkPoints.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace tagmesh::detail {

vtkSmartPointer<vtkPolyData> readObj(const std::filesystem::path& path)
{
  std::ifstream in(path, std::ios::binary);
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  std::vector<std::vector<long long>> faces;
  std::string line;
  long long lineNo = 0;
  auto fail = [&](const std::string& why) {
    throw Error(path.string() + ": OBJ line " + std::to_string(lineNo) + ": " + why);
  };
  while (std::getline(in, line)) {
    ++lineNo;
    const auto hash = line.find('#');
    if (hash != std::string::npos)
      line.erase(hash);
    std::istringstream s(line);
    std::string kw;
    if (!(s >> kw))
      continue;
    if (kw == "v") {
      double x[3];
      for (double& c : x) {
        std::string t;
        char* end = nullptr;
        if (!(s >> t) || (c = std::strtod(t.c_str(), &end), end == t.c_str() || *end))
          fail("a vertex needs three numbers");
      }
      points->InsertNextPoint(x);
    } else if (kw == "f") {
      std::vector<long long> f;
      for (std::string t; s >> t;) {
        const std::string head = t.substr(0, t.find('/'));
        char* end = nullptr;
        const long long i = std::strtoll(head.c_str(), &end, 10);
        if (head.empty() || *end || i == 0)
          fail("face index '" + t + "' is not a vertex number");
        const long long n = points->GetNumberOfPoints();
        f.push_back(i > 0 ? i - 1 : n + i); // negative: counted back from the last vertex read
      }
      if (f.size() < 3)
        fail("a face needs at least 3 vertices");
      faces.push_back(std::move(f));
    } else if (kw == "l" || kw == "p") {
      fail("line and point elements are not surface triangles");
    } else if (kw != "vt" && kw != "vn" && kw != "vp" && kw != "o" && kw != "g" && kw != "s" && kw != "usemtl" &&
               kw != "mtllib") {
      fail("unknown statement '" + kw.substr(0, 20) + "'");
    }
  }
  return polyDataOf(points, faces, path, "OBJ", 1);
}

} // namespace tagmesh::detail
