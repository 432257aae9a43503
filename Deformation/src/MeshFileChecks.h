#pragma once
// Private to MeshIO.cxx: the mesh formats VTK 9.1 does not read safely. Its legacy reader
// crashes on some cut-off or malformed files and its STL reader returns what it got from one
// without a word: the checks below count what the header promises against what the file
// holds and throw Error naming the file. Its OBJ and PLY readers crash as well: TagMesh reads
// those formats itself.
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <string>
#include <vector>

namespace tagmesh::detail {

void checkStlComplete(const std::filesystem::path& path);
void checkLegacyVtkComplete(const std::filesystem::path& path);

/// Wavefront OBJ: `v` and `f` statements (v, v/vt, v//vn, v/vt/vn; negative indices count
/// back), the usual others ignored; anything else an Error naming the line.
vtkSmartPointer<vtkPolyData> readObj(const std::filesystem::path& path);

/// PLY (ASCII, binary little- or big-endian), its header checked line by line: the vertex
/// element's x, y, z and the face element's index lists; other elements and properties are
/// read past. Errors name the file and what is wrong.
vtkSmartPointer<vtkPolyData> readPly(const std::filesystem::path& path);

/// Polygons of the 0-based vertex `faces` on `points`. Throws Error naming the file and
/// `format` for an index that is not a point, written as the file numbers its vertices
/// (`firstIndex` 1 for OBJ, 0 for PLY).
vtkSmartPointer<vtkPolyData> polyDataOf(vtkPoints* points, const std::vector<std::vector<long long>>& faces,
                                        const std::filesystem::path& path, const std::string& format, int firstIndex);

} // namespace tagmesh::detail
