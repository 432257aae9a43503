#pragma once
// The table of bad-input cases: what to build in the case's folder, the tagmesh arguments,
// and a fragment the one-line error must contain (the file or field at fault).
// In `args`: {fx} the shared fixture folder (a small phantom study, its segmentation and
// landmarks, valid meshes in every format), {case} this case's folder, {out} the output
// folder (it holds a file beforehand and must hold exactly that afterwards).
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace tagmesh::badinput {

struct Case {
  std::string name;
  std::string args;
  std::string fragment;
  std::function<void(const std::filesystem::path& caseDir, const std::filesystem::path& fx)> setup;
  bool needsNonRoot = false; ///< permission cases: root reads anything
};

const std::vector<Case>& cases();

/// gtest prints a case by its name (not its bytes) in test names and failures.
inline void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

/// Builds the fixture once per machine (guarded by a lock: ctest runs cases in parallel).
std::filesystem::path fixture();

} // namespace tagmesh::badinput
