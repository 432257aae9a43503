// `tagmesh repair-mesh`: the standard repairs of a surface that the model checks refuse
// (duplicate vertices, zero-area triangles, inconsistent or inward orientation, extra
// components), and what still stands in the way afterwards.
#include "Commands.h"

#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/SurfaceValidation.h"
#include "tagmesh/segmentation/Error.h"

#include <iostream>

namespace tagmesh::app {

void addRepairMeshCommand(CLI::App& app, const GlobalOptions& global)
{
  auto* cmd = app.add_subcommand("repair-mesh",
                                 "Standard repairs of a surface: merge duplicate vertices, drop zero-area triangles,\n"
                                 "orient consistently outwards, optionally keep the largest component\n"
                                 "Example: tagmesh repair-mesh scan.stl -o scan_repaired.vtp --largest-component");
  struct Args {
    std::string in, out;
    RepairOptions o;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("mesh", a->in, "Surface (.vtp .vtk .stl .obj .ply)")->required();
  cmd->add_option("-o,--output", a->out, "Repaired surface (.vtp .vtk .stl .obj .ply)")->required();
  cmd->add_flag("--largest-component", a->o.largestComponent, "Keep only the component with the most triangles");
  cmd->callback([a, &global]() {
    if (std::filesystem::weakly_canonical(a->in) == std::filesystem::weakly_canonical(a->out))
      throw Error("-o: " + a->out + " is the input mesh; write the repair to another file");
    const SurfaceRepair r = repairSurface(readTriangleMesh(a->in), a->o);
    writeTriangleMesh(r.mesh, a->out);
    if (global.quiet)
      return;
    for (const std::string& s : r.actions)
      std::cout << s << "\n";
    const std::string left = closedSurfaceProblem(r.mesh);
    std::cout << (r.actions.empty() ? "nothing to repair; " : "") << a->out << ": "
              << (left.empty() ? "a closed, outward-oriented surface" : "still: " + left) << "\n";
  });
}

} // namespace tagmesh::app
