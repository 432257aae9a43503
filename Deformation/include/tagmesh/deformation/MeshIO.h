#pragma once
// Mesh files by extension: .vtp (default), .vtk (legacy), .stl, .obj, .ply.
// Reading validates (exists, readable, not empty, finite coordinates); writing is atomic.
#include "tagmesh/deformation/TriangleMesh.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <filesystem>

namespace tagmesh {

vtkSmartPointer<vtkPolyData> readPolyData(const std::filesystem::path& path);
void writePolyData(vtkPolyData* mesh, const std::filesystem::path& path);

/// Triangle cells only (polygon, strip or line cells are an error naming `what`).
TriangleMesh toTriangleMesh(vtkPolyData* mesh, const std::string& what);
vtkSmartPointer<vtkPolyData> toPolyData(const TriangleMesh& mesh);

TriangleMesh readTriangleMesh(const std::filesystem::path& path);
void writeTriangleMesh(const TriangleMesh& mesh, const std::filesystem::path& path);

} // namespace tagmesh
