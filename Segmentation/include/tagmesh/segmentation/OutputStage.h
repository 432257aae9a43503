#pragma once
// Atomic outputs: every file of a run is written into a hidden staging folder inside the
// output folder and moved into place only by commit(). A run that throws (or is killed)
// before commit() leaves the output folder exactly as it was.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace tagmesh {

class OutputStage {
public:
  /// Creates `outputDir` if needed (removed again if the run fails and it was created here).
  explicit OutputStage(const std::filesystem::path& outputDir);
  ~OutputStage();
  OutputStage(const OutputStage&) = delete;
  OutputStage& operator=(const OutputStage&) = delete;

  /// Staging path for `relative` (parent folders created); write the file there.
  std::filesystem::path path(const std::filesystem::path& relative);
  /// Moves every staged top-level entry into the output folder, replacing older ones.
  void commit();

  const std::filesystem::path& outputDir() const { return outputDir_; }

private:
  std::filesystem::path outputDir_;
  std::filesystem::path stageDir_;
  bool createdOutputDir_ = false;
  bool committed_ = false;
  int stageSlot_ = -1, createdSlot_ = -1; ///< registered for removal on SIGINT/SIGTERM/SIGHUP
};

/// SIGINT, SIGTERM and SIGHUP remove what the run has staged or half written (staging
/// folders, temporary files, output folders it created and left empty) before the process
/// dies of the signal. The command installs this once at start.
void installInterruptCleanup();

/// Inputs are never written over: throws Error when `output` (a file or a folder) is one of
/// `inputs` (empty paths are skipped), before any work is done.
void refuseOutputOverInputs(const std::filesystem::path& output, const std::vector<std::filesystem::path>& inputs);

/// Writes `text` to `path` through a temporary sibling and a rename.
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

/// Calls `write` with a temporary sibling of `path` (same extension, for writers that choose
/// their format by it), then renames it to `path`. Throws Error, leaving nothing behind,
/// when `write` returns false or the rename fails.
void writeThroughTemporary(const std::filesystem::path& path,
                           const std::function<bool(const std::filesystem::path& temporary)>& write);

} // namespace tagmesh
