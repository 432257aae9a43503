#include "MeshViews.h"

#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/OutputStage.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkPNGWriter.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkWindowToImageFilter.h>

#include <Eigen/Geometry>

#include <cstdlib>

namespace tagmesh::app {

vtkSmartPointer<vtkActor> meshActor(const TriangleMesh& mesh)
{
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputData(toPolyData(mesh));
  normals->SplittingOff();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(normals->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.45, 0.40);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.35, 0.15, 0.12);
  return actor;
}

void writeWindowPng(vtkRenderWindow* window, const std::filesystem::path& png)
{
  window->Render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  writeThroughTemporary(png, [&](const std::filesystem::path& tmp) {
    auto w = vtkSmartPointer<vtkPNGWriter>::New();
    w->SetFileName(tmp.c_str());
    w->SetInputConnection(grab->GetOutputPort());
    w->Write();
    return w->GetErrorCode() == 0;
  });
}

bool canRender()
{
  const char* d = std::getenv("DISPLAY");
  return d && *d;
}

std::vector<MeshView> renderMeshViews(const TriangleMesh& mesh, const Eigen::Vector3d& axis,
                                      const Eigen::Vector3d& reference, const std::filesystem::path& dir, int size)
{
  if (!canRender())
    throw Error("rendering: no X display (run under xvfb-run)");
  auto actor = meshActor(mesh);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->AddActor(actor);
  renderer->SetBackground(1, 1, 1);
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetSize(size, size);
  window->SetMultiSamples(0); // the same pixels on every run
  window->AddRenderer(renderer);
  const Eigen::Vector3d centre = mesh.V.colwise().mean().transpose();
  const double extent = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
  const Eigen::Vector3d side = axis.cross(reference);
  struct View {
    const char* name;
    Eigen::Vector3d from, up;
  };
  const View views[] = {{"anterior", reference, axis}, {"lateral", side, axis}, {"base", axis, reference}};
  std::vector<MeshView> out;
  for (const View& v : views) {
    vtkCamera* cam = renderer->GetActiveCamera();
    const Eigen::Vector3d eye = centre + 1.9 * extent * v.from;
    cam->SetFocalPoint(centre.x(), centre.y(), centre.z());
    cam->SetPosition(eye.x(), eye.y(), eye.z());
    cam->SetViewUp(v.up.x(), v.up.y(), v.up.z());
    cam->SetViewAngle(30);
    renderer->ResetCameraClippingRange();
    const std::filesystem::path png = dir / (std::string(v.name) + ".png");
    writeWindowPng(window, png);
    out.push_back({v.name, png});
  }
  return out;
}

} // namespace tagmesh::app
