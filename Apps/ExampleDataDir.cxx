#include "Commands.h"

#include <system_error>

namespace tagmesh::app {

std::filesystem::path exampleDataDir()
{
  // Installed: <prefix>/bin/tagmesh -> <prefix>/share/tagmesh/ExampleData; else the source tree.
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed = exe.parent_path().parent_path() / "share/tagmesh/ExampleData";
    if (std::filesystem::is_directory(installed, ec))
      return installed;
  }
  return TAGMESH_EXAMPLE_DATA_DIR;
}

} // namespace tagmesh::app
