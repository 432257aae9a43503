#include "tagmesh/deformation/MeshIO.h"

#include "MeshFileChecks.h"

#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/OutputStage.h"
#include "tagmesh/deformation/VtkMessageCapture.h"

#include <vtkCellArray.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPoints.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <fstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace tagmesh {
namespace {

std::string lowerExtension(const fs::path& p)
{
  std::string e = p.extension().string();
  for (auto& c : e)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

const char* kFormats = ".vtp, .vtk, .stl, .obj or .ply";

} // namespace

vtkSmartPointer<vtkPolyData> readPolyData(const fs::path& path)
{
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw Error(path.string() + ": no such mesh file");
  if (!fs::is_regular_file(path, ec))
    throw Error(path.string() + ": not a regular file");
  if (::access(path.c_str(), R_OK) != 0)
    throw Error(path.string() + ": cannot read mesh file (permission denied)");
  if (fs::file_size(path, ec) == 0)
    throw Error(path.string() + ": empty mesh file");
  const std::string ext = lowerExtension(path);
  vtkSmartPointer<vtkPolyData> out;
  const VtkMessageCapture messages; // VTK's complaints about the file, instead of stderr
  if (ext == ".vtp") {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    if (!r->CanReadFile(path.c_str()))
      throw Error(path.string() + ": not a VTK XML PolyData (.vtp) file");
    r->SetFileName(path.c_str());
    r->Update();
    if (r->GetErrorCode())
      throw Error(path.string() + ": corrupt VTK XML PolyData file");
    out = r->GetOutput();
  } else if (ext == ".vtk") {
    detail::checkLegacyVtkComplete(path);
    auto r = vtkSmartPointer<vtkPolyDataReader>::New();
    r->SetFileName(path.c_str());
    if (!r->IsFilePolyData())
      throw Error(path.string() + ": not a legacy VTK POLYDATA file");
    r->Update();
    out = r->GetOutput();
  } else if (ext == ".stl") {
    detail::checkStlComplete(path);
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(path.c_str());
    r->Update();
    out = r->GetOutput();
  } else if (ext == ".obj") {
    out = detail::readObj(path);
  } else if (ext == ".ply") {
    out = detail::readPly(path);
  } else {
    throw Error(path.string() + ": unknown mesh extension '" + ext + "' (expected " + kFormats + ")");
  }
  if (!messages.problems().empty())
    throw Error(path.string() + ": corrupt or truncated file (" + messages.firstProblem() + ")");
  if (!out || out->GetNumberOfPoints() == 0 || out->GetNumberOfCells() == 0)
    throw Error(path.string() + ": mesh has no points or no cells (empty or unreadable file)");
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i) {
    double p[3];
    out->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw Error(path.string() + ": point " + std::to_string(i) + " has a non-finite coordinate");
  }
  return out;
}

void writePolyData(vtkPolyData* mesh, const fs::path& path)
{
  const std::string ext = lowerExtension(path);
  if (ext != ".vtp" && ext != ".vtk" && ext != ".stl" && ext != ".obj" && ext != ".ply")
    throw Error(path.string() + ": unknown mesh extension '" + ext + "' (expected " + kFormats + ")");
  writeThroughTemporary(path, [&](const fs::path& tmp) {
    if (ext == ".vtp") {
      auto w = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
      w->SetInputData(mesh);
      w->SetFileName(tmp.c_str());
      w->SetDataModeToAppended();
      w->SetCompressorTypeToZLib();
      return w->Write() == 1;
    }
    if (ext == ".vtk") {
      auto w = vtkSmartPointer<vtkPolyDataWriter>::New();
      w->SetInputData(mesh);
      w->SetFileName(tmp.c_str());
      w->SetFileVersion(42); // readable by older VTK and by most tools
      return w->Write() == 1;
    }
    if (ext == ".stl") {
      auto w = vtkSmartPointer<vtkSTLWriter>::New();
      w->SetInputData(mesh);
      w->SetFileName(tmp.c_str());
      w->SetFileTypeToBinary();
      return w->Write() == 1;
    }
    if (ext == ".obj") {
      auto w = vtkSmartPointer<vtkOBJWriter>::New();
      w->SetInputData(mesh);
      w->SetFileName(tmp.c_str());
      return w->Write() == 1;
    }
    auto w = vtkSmartPointer<vtkPLYWriter>::New();
    w->SetInputData(mesh);
    w->SetFileName(tmp.c_str());
    w->SetFileTypeToBinary();
    return w->Write() == 1;
  });
}

TriangleMesh toTriangleMesh(vtkPolyData* mesh, const std::string& what)
{
  if (mesh->GetNumberOfVerts() || mesh->GetNumberOfLines() || mesh->GetNumberOfStrips())
    throw Error(what + ": expected triangles only, found vertex, line or strip cells");
  TriangleMesh m;
  m.V.resize(mesh->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i) {
    double p[3];
    mesh->GetPoint(i, p);
    m.V.row(i) << p[0], p[1], p[2];
  }
  vtkCellArray* polys = mesh->GetPolys();
  m.F.resize(polys->GetNumberOfCells(), 3);
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  polys->InitTraversal();
  for (Eigen::Index c = 0; polys->GetNextCell(npts, ids); ++c) {
    if (npts != 3)
      throw Error(what + ": cell " + std::to_string(c) + " has " + std::to_string(npts) +
                  " vertices, expected triangles only");
    for (int k = 0; k < 3; ++k)
      if (ids[k] < 0 || ids[k] >= mesh->GetNumberOfPoints())
        throw Error(what + ": cell " + std::to_string(c) + " refers to point " + std::to_string(ids[k]) + " of " +
                    std::to_string(mesh->GetNumberOfPoints()));
    m.F.row(c) << static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]);
  }
  if (m.F.rows() == 0)
    throw Error(what + ": mesh has no triangles");
  return m;
}

vtkSmartPointer<vtkPolyData> toPolyData(const TriangleMesh& m)
{
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(m.V.rows());
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    pts->SetPoint(i, m.V(i, 0), m.V(i, 1), m.V(i, 2));
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const vtkIdType ids[3] = {m.F(f, 0), m.F(f, 1), m.F(f, 2)};
    polys->InsertNextCell(3, ids);
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(pts);
  out->SetPolys(polys);
  return out;
}

TriangleMesh readTriangleMesh(const fs::path& path) { return toTriangleMesh(readPolyData(path), path.string()); }

void writeTriangleMesh(const TriangleMesh& mesh, const fs::path& path) { writePolyData(toPolyData(mesh), path); }

} // namespace tagmesh
