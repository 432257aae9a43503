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
