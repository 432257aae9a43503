// `tagmesh generic-model`: write the generic LV model (ExampleData/lv_model.vtp).
#include "Commands.h"

#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/MeshMeasures.h"
#include "tagmesh/phantom/GenericModel.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"

#include <filesystem>
#include <iostream>

namespace tagmesh::app {

void addGenericModelCommand(CLI::App& app, const GlobalOptions& global)
{
  auto* cmd = app.add_subcommand("generic-model",
                                 "Write the generic LV model: the phantom's generic shell, segmented and surfaced\n"
                                 "like a segmentation-derived mesh, in the model frame (mm, z from apex to base)\n"
                                 "Example: tagmesh generic-model -o lv_model.vtp --vertices 2800");
  auto out = std::make_shared<std::string>();
  auto vertices = std::make_shared<int>(2800);
  cmd->add_option("-o,--output", *out, "Mesh file (.vtp, .vtk, .stl, .obj, .ply)")->required();
  cmd->add_option("--vertices", *vertices, "Target vertex count")
      ->check(CLI::Range(200, 200000))
      ->capture_default_str();
  cmd->callback([out, vertices, &global]() {
    const std::filesystem::path p(*out);
    std::error_code ec;
    if (!p.parent_path().empty() && !std::filesystem::is_directory(p.parent_path(), ec))
      throw Error("output folder " + p.parent_path().string() + " does not exist");
    const TriangleMesh m = phantom::makeGenericModel(phantom::LVShape{}, *vertices);
    writeTriangleMesh(m, p);
    if (!global.quiet)
      std::cout << "generic model written to " << *out << ": " << m.V.rows() << " vertices, " << m.F.rows()
                << " triangles, enclosed volume " << formatNumber(enclosedVolume(m) / 1000, 1) << " mL\n";
  });
}

} // namespace tagmesh::app
