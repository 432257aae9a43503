#pragma once
// The `tagmesh` subcommands: one file each, registered by main().
#include <CLI/CLI.hpp>

#include <filesystem>

namespace tagmesh::app {

struct GlobalOptions {
  bool verbose = false;
  bool quiet = false;
};

/// ExampleData: the installed copy next to the executable, else the source tree's.
std::filesystem::path exampleDataDir();

void addPhantomCommand(CLI::App& app, const GlobalOptions& global);
void addGenericModelCommand(CLI::App& app, const GlobalOptions& global);
void addDemoCommand(CLI::App& app, const GlobalOptions& global);
void addDeformCommand(CLI::App& app, const GlobalOptions& global);
void addQualityCommand(CLI::App& app, const GlobalOptions& global);
void addCompareCommand(CLI::App& app, const GlobalOptions& global);
void addSegmentCommand(CLI::App& app, const GlobalOptions& global);
void addLandmarksCommand(CLI::App& app, const GlobalOptions& global);
void addBuildModelCommand(CLI::App& app, const GlobalOptions& global);
void addFitCommand(CLI::App& app, const GlobalOptions& global);
void addSlabCommand(CLI::App& app, const GlobalOptions& global);
void addDeformVolumeCommand(CLI::App& app, const GlobalOptions& global);
void addSculptCommand(CLI::App& app, const GlobalOptions& global);
void addRepairMeshCommand(CLI::App& app, const GlobalOptions& global);

} // namespace tagmesh::app
