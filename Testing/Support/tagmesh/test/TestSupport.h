#pragma once
// Helpers shared by every TagMesh test executable: the message of a tagmesh::Error,
// temporary folders, running the tagmesh command.
#include "tagmesh/segmentation/Error.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace tagmesh::test {

/// The message of the tagmesh::Error that `f` throws, or "" when it throws none.
inline std::string errorOf(const std::function<void()>& f)
{
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

/// ExampleData's phantom study (the demo's), with its truth.
inline const std::filesystem::path kExampleStudy = std::filesystem::path(TAGMESH_SOURCE_DIR) / "ExampleData/study";

/// A fresh (removed) path under the build's test folder.
inline std::filesystem::path tempDir(const std::string& name)
{
  const char* base = std::getenv("TAGMESH_TEST_TMP");
  std::filesystem::path p = std::filesystem::path(base ? base : "/tmp") / ("tagmesh-" + name);
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p.parent_path());
  return p;
}

struct CommandResult {
  int exitCode = -1;
  std::string err;
};

#ifdef TAGMESH_EXE
/// Runs `tagmesh <args>` with stdout discarded and stderr captured.
inline CommandResult runTagmesh(const std::string& args)
{
  // One file per test process: ctest runs tests in parallel.
  const std::filesystem::path errFile = tempDir("stderr-" + std::to_string(::getpid()) + ".txt");
  const std::string cmd = std::string(TAGMESH_EXE) + " " + args + " >/dev/null 2>" + errFile.string();
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (FILE* f = std::fopen(errFile.c_str(), "r")) {
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0)
      r.err.append(buf, n);
    std::fclose(f);
  }
  return r;
}
#endif

inline std::filesystem::path exampleData() { return std::filesystem::path(TAGMESH_SOURCE_DIR) / "ExampleData"; }

} // namespace tagmesh::test
