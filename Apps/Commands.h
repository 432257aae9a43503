#pragma once
// The `tagmesh` subcommands: one file each, registered by main().
#include <CLI/CLI.hpp>

namespace tagmesh::app {

struct GlobalOptions {
  bool verbose = false;
  bool quiet = false;
};

void addPhantomCommand(CLI::App& app, const GlobalOptions& global);
void addGenericModelCommand(CLI::App& app, const GlobalOptions& global);
void addDemoCommand(CLI::App& app, const GlobalOptions& global);
void addDeformCommand(CLI::App& app, const GlobalOptions& global);
void addQualityCommand(CLI::App& app, const GlobalOptions& global);
void addCompareCommand(CLI::App& app, const GlobalOptions& global);
void addSegmentCommand(CLI::App& app, const GlobalOptions& global);
void addLandmarksCommand(CLI::App& app, const GlobalOptions& global);
void addBuildModelCommand(CLI::App& app, const GlobalOptions& global);

} // namespace tagmesh::app
