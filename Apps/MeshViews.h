#pragma once
// Pictures of a fitted LV surface from three views (PNG by VTK off-screen rendering): from
// the side along the reference direction, from the side at 90 degrees, and from the base
// looking down the long axis. Rendering needs a display (X server; `xvfb-run` when headless).
#include "tagmesh/deformation/TriangleMesh.h"

#include <Eigen/Core>
#include <vtkActor.h>
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <string>
#include <vector>

namespace tagmesh::app {

struct MeshView {
  std::string name;       ///< "anterior", "lateral", "base"
  std::filesystem::path png;
};

/// The look of every TagMesh picture: a shaded surface with its triangle edges.
vtkSmartPointer<vtkActor> meshActor(const TriangleMesh& mesh);
/// Renders `window` and writes its pixels as PNG (atomically).
void writeWindowPng(vtkRenderWindow* window, const std::filesystem::path& png);

/// True when an X display is there to render on.
bool canRender();

/// Writes `<dir>/<name>.png` for the three views, `size` pixels square; `axis` (apex -> base)
/// and `reference` set the cameras. Throws Error when rendering fails.
std::vector<MeshView> renderMeshViews(const TriangleMesh& mesh, const Eigen::Vector3d& axis,
                                      const Eigen::Vector3d& reference, const std::filesystem::path& dir, int size = 400);

} // namespace tagmesh::app
