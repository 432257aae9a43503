// `tagmesh deform-volume`: volumetric Laplacian deformation of a tetrahedral mesh (or of a
// closed surface meshed into tetrahedra): handles moved, fixed regions kept.
#include "Commands.h"

#include "tagmesh/deformation/FemExport.h"
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/TetMeshing.h"
#include "tagmesh/deformation/VolumeLaplacianDeformation.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/OutputStage.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <iostream>

namespace tagmesh::app {
namespace {

// Vertices inside an axis-aligned box (6 numbers: min x y z, max x y z) or a sphere (4
// numbers: centre x y z, radius).
std::vector<int> selectVertices(const Eigen::MatrixX3d& V, const std::vector<double>& region, const std::string& option)
{
  std::vector<int> out;
  if (region.size() == 6) {
    const Eigen::Vector3d lo(region[0], region[1], region[2]), hi(region[3], region[4], region[5]);
    if ((hi - lo).minCoeff() < 0)
      throw Error(option + ": the box's maximum corner is below its minimum");
    for (Eigen::Index i = 0; i < V.rows(); ++i)
      if ((V.row(i).transpose() - lo).minCoeff() >= 0 && (hi - V.row(i).transpose()).minCoeff() >= 0)
        out.push_back(static_cast<int>(i));
  } else if (region.size() == 4) {
    if (!(region[3] > 0))
      throw Error(option + ": the sphere's radius must be positive");
    const Eigen::Vector3d c(region[0], region[1], region[2]);
    for (Eigen::Index i = 0; i < V.rows(); ++i)
      if ((V.row(i).transpose() - c).norm() <= region[3])
        out.push_back(static_cast<int>(i));
  } else
    throw Error(option + ": give a box (6 numbers) or a sphere (4 numbers)");
  if (out.empty())
    throw Error(option + ": selects no vertex of the mesh");
  return out;
}

} // namespace

void addDeformVolumeCommand(CLI::App& app, const GlobalOptions& global)
{
  auto* cmd = app.add_subcommand(
      "deform-volume", "Volumetric Laplacian deformation of a tetrahedral mesh: a handle region moved, fixed\n"
                       "regions kept, the rest following (single or bi-Laplacian, cotangent weights)\n"
                       "Example: tagmesh deform-volume --mesh slab/volume_bi.vtu --handle 45 10 9 55 20 11 --move 0 0 10\n"
                       "           --fixed 0 0 0 0.1 30 10 --fixed 99.9 0 0 100 30 10 -o out");
  struct Args {
    std::string mesh, out, order = "bi", cells = "voronoi";
    std::vector<double> handle, move;
    std::vector<std::vector<double>> fixed;
    TetMeshOptions tets;
    bool json = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--mesh", a->mesh, "Tetrahedral mesh (.vtu) or closed surface (.vtp .vtk .stl .obj .ply)")->required();
  cmd->add_option("--handle", a->handle, "Handle region: box (xmin ymin zmin xmax ymax zmax) or sphere (x y z r), mm")
      ->required();
  cmd->add_option("--move", a->move, "Displacement of the handle, mm (x y z)")->expected(3)->required();
  cmd->add_option("--fixed", a->fixed, "A fixed region: box (6 numbers) or sphere (4); repeat for more")
      ->allow_extra_args(false);
  cmd->add_option("--order", a->order, "single or bi (bi-Laplacian)")->check(CLI::IsMember({"single", "bi"}))->capture_default_str();
  cmd->add_option("--cells", a->cells, "Dual cells of the mass matrix: voronoi or barycentric")
      ->check(CLI::IsMember({"voronoi", "barycentric"}))
      ->capture_default_str();
  cmd->add_option("--cell-size", a->tets.cellSize, "When meshing a surface: tetrahedron size, mm")
      ->check(CLI::Range(0.1, 100.0))
      ->capture_default_str();
  cmd->add_option("-o,--output", a->out, "Output folder")->required();
  cmd->add_flag("--json", a->json, "Print the summary as JSON");
  cmd->callback([a, &global]() {
    refuseOutputOverInputs(a->out, {a->mesh});
    const auto t0 = std::chrono::steady_clock::now();
    const std::filesystem::path in(a->mesh);
    TetMesh mesh;
    if (in.extension() == ".vtu")
      mesh = readTetMeshVtu(in);
    else {
      a->tets.facetSize = a->tets.cellSize;
      mesh = tetrahedralize(readTriangleMesh(in), a->tets);
    }
    const std::vector<int> handle = selectVertices(mesh.V, a->handle, "--handle");
    std::vector<bool> used(mesh.V.rows(), false);
    std::vector<int> constrained;
    for (int v : handle) {
      used[v] = true;
      constrained.push_back(v);
    }
    for (std::size_t k = 0; k < a->fixed.size(); ++k)
      for (int v : selectVertices(mesh.V, a->fixed[k], "--fixed #" + std::to_string(k + 1)))
        if (!used[v]) {
          used[v] = true;
          constrained.push_back(v);
        }
    const auto t1 = std::chrono::steady_clock::now();
    const VolumeLaplacianDeformation d(mesh, constrained, a->order == "bi" ? LaplacianOrder::Bi : LaplacianOrder::Single,
                                       a->cells == "voronoi" ? DualCell::Voronoi : DualCell::Barycentric);
    const auto t2 = std::chrono::steady_clock::now();
    Eigen::MatrixX3d targets(constrained.size(), 3);
    const Eigen::RowVector3d move(a->move[0], a->move[1], a->move[2]);
    for (std::size_t k = 0; k < constrained.size(); ++k)
      targets.row(static_cast<Eigen::Index>(k)) = mesh.V.row(constrained[k]) + (k < handle.size() ? move : Eigen::RowVector3d::Zero());
    TetMesh out = mesh;
    out.V = d.solve(targets);
    const auto t3 = std::chrono::steady_clock::now();
    const TetQuality before = tetQuality(mesh), after = tetQuality(out);
    OutputStage stage(a->out);
    writeTetMeshVtu(out, stage.path("deformed.vtu"));
    writeTriangleMesh(TriangleMesh{out.V, boundaryFaces(out)}, stage.path("deformed_surface.vtp"));
    auto secs = [](auto x, auto y) { return std::chrono::duration<double>(y - x).count(); };
    const nlohmann::json s = {{"mesh", a->mesh}, {"nodes", mesh.V.rows()}, {"tetrahedra", mesh.T.rows()},
                              {"handle_vertices", handle.size()}, {"fixed_vertices", constrained.size() - handle.size()},
                              {"order", a->order}, {"cells", a->cells},
                              {"volume_change_percent", 100 * (after.volume - before.volume) / before.volume},
                              {"inverted_tets", after.inverted},
                              {"seconds", {{"read", secs(t0, t1)}, {"factor", secs(t1, t2)}, {"solve", secs(t2, t3)}}}};
    writeFileAtomically(stage.path("deform_volume.json"), s.dump(2) + "\n");
    stage.commit();
    if (global.quiet)
      return;
    if (a->json) {
      std::cout << s.dump(2) << "\n";
      return;
    }
    std::cout << "deformed " << mesh.T.rows() << " tetrahedra (" << a->order << "-Laplacian; " << handle.size()
              << " handle, " << constrained.size() - handle.size() << " fixed vertices): volume change "
              << formatNumber(s["volume_change_percent"].get<double>(), 2) << " %, " << after.inverted
              << " inverted; factor " << formatNumber(secs(t1, t2), 3) << " s, solve " << formatNumber(secs(t2, t3), 3)
              << " s -> " << a->out << "/deformed.vtu\n";
  });
}

} // namespace tagmesh::app
