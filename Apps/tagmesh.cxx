// tagmesh: tagged cardiac MRI to a fitted LV mesh and its material markers.
// Exit codes: 0 success, 2 bad input (one-line message), 1 internal failure.
#include "Commands.h"

#include "tagmesh/deformation/VtkMessageCapture.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/LibraryMessages.h"
#include "tagmesh/segmentation/OutputStage.h"
#include "tagmesh/segmentation/Version.h"

#include <cstring>
#include <iostream>
#include <malloc.h>

int main(int argc, char** argv)
{
  // Factorisations allocate and free megabytes per solve; keeping freed memory in the heap
  // instead of returning it to the system avoids faulting it in again (about 2x on a fit).
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  CLI::App app{"TagMesh: tagged cardiac MRI -> fitted left-ventricle surface and volume meshes with material markers.\n"
               "Example: tagmesh demo -o demo-output"};
  app.name("tagmesh");
  app.set_version_flag("--version", std::string("tagmesh ") + TAGMESH_VERSION);
  app.require_subcommand(1);
  app.fallthrough(); // --quiet and --verbose also work after the subcommand
  tagmesh::app::GlobalOptions global;
  app.add_flag("-v,--verbose", global.verbose, "Print more detail");
  app.add_flag("-q,--quiet", global.quiet, "Print nothing but errors; no progress bar");
  tagmesh::app::addPhantomCommand(app, global);
  tagmesh::app::addGenericModelCommand(app, global);
  tagmesh::app::addSegmentCommand(app, global);
  tagmesh::app::addLandmarksCommand(app, global);
  tagmesh::app::addBuildModelCommand(app, global);
  tagmesh::app::addFitCommand(app, global);
  tagmesh::app::addSlabCommand(app, global);
  tagmesh::app::addDeformVolumeCommand(app, global);
  tagmesh::app::addSculptCommand(app, global);
  tagmesh::app::addCompareCommand(app, global);
  tagmesh::app::addDeformCommand(app, global);
  tagmesh::app::addQualityCommand(app, global);
  tagmesh::app::addRepairMeshCommand(app, global);
  tagmesh::app::addDemoCommand(app, global);
  // ITK, GDCM and VTK speak only with --verbose: every problem becomes one error line of ours.
  bool verbose = false;
  for (int i = 1; i < argc; ++i)
    verbose = verbose || !std::strcmp(argv[i], "-v") || !std::strcmp(argv[i], "--verbose");
  tagmesh::installInterruptCleanup();
  tagmesh::setLibraryMessages(verbose);
  tagmesh::setVtkMessages(verbose);
  // CLI11 takes an unknown first word for a missing subcommand: name it.
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
      known = known || sub->get_name() == argv[1];
    if (!known) {
      std::cerr << "tagmesh: error: unknown subcommand '" << argv[1] << "' (see tagmesh --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "tagmesh: error: " << e.what() << " (see tagmesh --help)\n";
    return 2;
  } catch (const tagmesh::Error& e) {
    std::cerr << "tagmesh: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tagmesh: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
