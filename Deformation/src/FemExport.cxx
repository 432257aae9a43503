#include "tagmesh/deformation/FemExport.h"

#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/OutputStage.h"
#include "tagmesh/deformation/VtkMessageCapture.h"

#include <Eigen/Geometry>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkCell.h>
#include <vtkTetra.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <vector>

namespace tagmesh {

Eigen::MatrixX3i boundaryFaces(const TetMesh& m)
{
  // Faces of a positively oriented tet (v0..v3), each counter-clockwise seen from outside.
  static const int face[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  std::map<std::array<int, 3>, std::pair<int, std::array<int, 3>>> count;
  for (Eigen::Index t = 0; t < m.T.rows(); ++t)
    for (const auto& f : face) {
      std::array<int, 3> tri{m.T(t, f[0]), m.T(t, f[1]), m.T(t, f[2])};
      std::array<int, 3> key = tri;
      std::sort(key.begin(), key.end());
      auto& e = count[key];
      ++e.first;
      e.second = tri;
    }
  std::vector<std::array<int, 3>> out;
  for (const auto& [key, e] : count)
    if (e.first == 1)
      out.push_back(e.second);
  Eigen::MatrixX3i F(static_cast<Eigen::Index>(out.size()), 3);
  for (std::size_t i = 0; i < out.size(); ++i)
    F.row(static_cast<Eigen::Index>(i)) << out[i][0], out[i][1], out[i][2];
  return F;
}

std::map<std::string, Eigen::MatrixX3i> lvSurfaces(const TetMesh& m, const Eigen::Vector3d& axis,
                                                   const Eigen::Vector3d& basePoint, double length)
{
  const Eigen::MatrixX3i F = boundaryFaces(m);
  const Eigen::Index n = F.rows();
  std::vector<int> region(n, -1); // 0 base, else component id + 1
  std::vector<double> area(n);
  for (Eigen::Index f = 0; f < n; ++f) {
    const Eigen::Vector3d a = m.V.row(F(f, 0)), b = m.V.row(F(f, 1)), c = m.V.row(F(f, 2));
    const Eigen::Vector3d nrm = (b - a).cross(c - a);
    area[f] = 0.5 * nrm.norm();
    const double level = ((a + b + c) / 3.0 - basePoint).dot(axis);
    if (nrm.norm() > 0 && nrm.normalized().dot(axis) > std::cos(30.0 * M_PI / 180.0) && level > -0.08 * length)
      region[f] = 0;
  }
  // Components of the other faces, by shared edges.
  std::map<std::pair<int, int>, std::vector<Eigen::Index>> edges;
  for (Eigen::Index f = 0; f < n; ++f)
    for (int k = 0; k < 3; ++k)
      edges[std::minmax(F(f, k), F(f, (k + 1) % 3))].push_back(f);
  int components = 0;
  for (Eigen::Index seed = 0; seed < n; ++seed) {
    if (region[seed] != -1)
      continue;
    ++components;
    std::vector<Eigen::Index> stack{seed};
    region[seed] = components;
    while (!stack.empty()) {
      const Eigen::Index f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
        for (Eigen::Index g : edges[std::minmax(F(f, k), F(f, (k + 1) % 3))])
          if (region[g] == -1) {
            region[g] = components;
            stack.push_back(g);
          }
    }
  }
  // The two largest are the epi- and endocardium; small islands on the base rim (tilted facets
  // between base facets) belong to the base.
  std::vector<double> componentArea(components + 1, 0.0);
  double total = 0;
  for (Eigen::Index f = 0; f < n; ++f) {
    componentArea[region[f]] += area[f];
    total += area[f];
  }
  std::vector<int> order(components);
  std::iota(order.begin(), order.end(), 1);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return componentArea[a] > componentArea[b]; });
  if (components < 2 || (components > 2 && componentArea[order[2]] > 0.02 * total))
    throw Error("FEM surfaces: removing the base leaves " + std::to_string(components) +
                " surfaces, expected the endocardium and the epicardium");
  const int epi = order[0], endo = order[1];
  for (Eigen::Index f = 0; f < n; ++f)
    if (region[f] != epi && region[f] != endo)
      region[f] = 0;
  std::map<std::string, std::vector<Eigen::Index>> rows;
  for (Eigen::Index f = 0; f < n; ++f)
    rows[region[f] == 0 ? "base" : (region[f] == epi ? "epi" : "endo")].push_back(f);
  (void)endo;
  std::map<std::string, Eigen::MatrixX3i> out;
  for (const auto& [name, r] : rows) {
    Eigen::MatrixX3i S(static_cast<Eigen::Index>(r.size()), 3);
    for (std::size_t i = 0; i < r.size(); ++i)
      S.row(static_cast<Eigen::Index>(i)) = F.row(r[i]);
    out[name] = S;
  }
  return out;
}

TetMesh toTetMesh(vtkUnstructuredGrid* g, const std::string& what)
{
  if (!g || g->GetNumberOfPoints() < 4 || g->GetNumberOfCells() < 1)
    throw Error(what + ": empty tetrahedral mesh");
  TetMesh m;
  m.V.resize(g->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i) {
    const double* p = g->GetPoint(i);
    m.V.row(i) << p[0], p[1], p[2];
  }
  if (!m.V.allFinite())
    throw Error(what + ": non-finite node coordinates");
  m.T.resize(g->GetNumberOfCells(), 4);
  for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) {
    if (g->GetCellType(c) != VTK_TETRA)
      throw Error(what + ": cell " + std::to_string(c) + " is not a tetrahedron (type " +
                  std::to_string(g->GetCellType(c)) + ")");
    vtkCell* cell = g->GetCell(c);
    for (int k = 0; k < 4; ++k)
      m.T(c, k) = static_cast<int>(cell->GetPointId(k));
    const Eigen::Vector3d a = m.V.row(m.T(c, 0)), b = m.V.row(m.T(c, 1)), cc = m.V.row(m.T(c, 2)), d = m.V.row(m.T(c, 3));
    if ((b - a).dot((cc - a).cross(d - a)) < 0)
      std::swap(m.T(c, 2), m.T(c, 3)); // positively oriented, as TetMesh promises
  }
  return m;
}

vtkSmartPointer<vtkUnstructuredGrid> toUnstructuredGrid(const TetMesh& m)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    points->InsertNextPoint(m.V(i, 0), m.V(i, 1), m.V(i, 2));
  grid->SetPoints(points);
  grid->Allocate(m.T.rows());
  for (Eigen::Index t = 0; t < m.T.rows(); ++t) {
    const vtkIdType ids[4] = {m.T(t, 0), m.T(t, 1), m.T(t, 2), m.T(t, 3)};
    grid->InsertNextCell(VTK_TETRA, 4, ids);
  }
  return grid;
}

TetMesh readTetMeshVtu(const std::filesystem::path& path)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(path.string() + ": no such tetrahedral mesh file");
  auto r = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  if (!r->CanReadFile(path.c_str()))
    throw Error(path.string() + ": not a VTK XML unstructured grid (.vtu)");
  const VtkMessageCapture messages;
  r->SetFileName(path.c_str());
  r->Update();
  if (!messages.problems().empty())
    throw Error(path.string() + ": corrupt or truncated file (" + messages.firstProblem() + ")");
  return toTetMesh(r->GetOutput(), path.string());
}

void writeTetMeshVtu(const TetMesh& m, const std::filesystem::path& path)
{
  auto grid = toUnstructuredGrid(m);
  writeThroughTemporary(path, [&](const std::filesystem::path& tmp) {
    auto w = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
    w->SetFileName(tmp.c_str());
    w->SetInputData(grid);
    w->SetDataModeToBinary();
    return w->Write() == 1;
  });
}

void writeFebio(const TetMesh& m, const std::map<std::string, Eigen::MatrixX3i>& surfaces,
                const std::filesystem::path& path)
{
  std::string s = "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n"
                  "<!-- TagMesh: fitted LV myocardium, patient LPS mm. Add Material, MeshDomains, Boundary and "
                  "Loads for a simulation. -->\n"
                  "<febio_spec version=\"3.0\">\n  <Module type=\"solid\"/>\n  <Mesh>\n    <Nodes name=\"myocardium\">\n";
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    s += "      <node id=\"" + std::to_string(i + 1) + "\">" + formatNumber(m.V(i, 0)) + "," + formatNumber(m.V(i, 1)) +
         "," + formatNumber(m.V(i, 2)) + "</node>\n";
  s += "    </Nodes>\n    <Elements type=\"tet4\" name=\"myocardium\">\n";
  for (Eigen::Index t = 0; t < m.T.rows(); ++t)
    s += "      <elem id=\"" + std::to_string(t + 1) + "\">" + std::to_string(m.T(t, 0) + 1) + "," +
         std::to_string(m.T(t, 1) + 1) + "," + std::to_string(m.T(t, 2) + 1) + "," + std::to_string(m.T(t, 3) + 1) +
         "</elem>\n";
  s += "    </Elements>\n";
  for (const auto& [name, F] : surfaces) {
    s += "    <Surface name=\"" + name + "\">\n";
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      s += "      <tri3 id=\"" + std::to_string(f + 1) + "\">" + std::to_string(F(f, 0) + 1) + "," +
           std::to_string(F(f, 1) + 1) + "," + std::to_string(F(f, 2) + 1) + "</tri3>\n";
    s += "    </Surface>\n";
  }
  s += "  </Mesh>\n</febio_spec>\n";
  writeFileAtomically(path, s);
}

} // namespace tagmesh
