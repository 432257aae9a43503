#pragma once
// Private to MeshIO.cxx: structural checks of mesh files before VTK's readers see them. VTK
// 9.1's legacy and PLY readers crash on some cut-off files, and its STL reader returns what it
// got from one without a word; these checks count what the header promises against what the
// file holds and throw Error naming the file when it is short.
#include <filesystem>

namespace tagmesh::detail {

void checkStlComplete(const std::filesystem::path& path);
void checkLegacyVtkComplete(const std::filesystem::path& path);
void checkPlyComplete(const std::filesystem::path& path);

} // namespace tagmesh::detail

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace tagmesh::detail {

/// Wavefront OBJ read by TagMesh itself (VTK 9.1's reader crashes on malformed face lines):
/// `v` and `f` statements (v, v/vt, v//vn, v/vt/vn; negative indices count back), the usual
/// others ignored; anything else an Error naming the line.
vtkSmartPointer<vtkPolyData> readObj(const std::filesystem::path& path);

} // namespace tagmesh::detail

namespace tagmesh::detail {

/// PLY (ASCII, binary little- or big-endian) read by TagMesh itself (VTK 9.1's reader crashes
/// on malformed files): the vertex element's x, y, z and the face element's index lists;
/// other elements and properties are read past. Errors name the file and what is wrong.
vtkSmartPointer<vtkPolyData> readPly(const std::filesystem::path& path);

} // namespace tagmesh::detail
