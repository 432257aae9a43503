#include "tagmesh/deformation/vtkTagMeshSurfaceFitFilter.h"

#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/vtkTagMeshFilterSupport.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>

vtkStandardNewMacro(vtkTagMeshSurfaceFitFilter);

namespace {

bool samePass1Options(const tagmesh::LsoOptions& a, const tagmesh::LsoOptions& b)
{
  return a.target == b.target && a.weight == b.weight && a.featureAngle == b.featureAngle &&
         a.anchorFeatures == b.anchorFeatures && a.projectToInput == b.projectToInput;
}

void writeStage(vtkInformationVector** in, vtkInformationVector* out, int port, const Eigen::MatrixX3d& V)
{
  vtkPolyData* input = vtkPolyData::GetData(in[0]);
  vtkPolyData* output = vtkPolyData::GetData(out, port);
  output->ShallowCopy(input);
  output->SetPoints(tagmesh::toPolyData(tagmesh::TriangleMesh{V, {}})->GetPoints());
}

} // namespace

vtkTagMeshSurfaceFitFilter::vtkTagMeshSurfaceFitFilter() { this->SetNumberOfOutputPorts(4); }

void vtkTagMeshSurfaceFitFilter::SetLandmarks(const std::vector<tagmesh::SurfacePoint>& model, vtkPoints* image)
{
  this->ModelLandmarks = model;
  this->ImageLandmarks = image;
  this->Modified();
}

void vtkTagMeshSurfaceFitFilter::SetOptions(const tagmesh::SurfaceFitOptions& options)
{
  this->Options = options;
  this->Modified();
}

void vtkTagMeshSurfaceFitFilter::SetBasePlane(const tagmesh::Plane& base)
{
  this->BasePlane = base;
  this->Modified();
}

void vtkTagMeshSurfaceFitFilter::RemoveBasePlane()
{
  this->BasePlane.reset();
  this->Modified();
}

void vtkTagMeshSurfaceFitFilter::SetContours(const std::vector<tagmesh::PlaneContours>& contours)
{
  this->Contours = contours;
  this->Modified();
}

int vtkTagMeshSurfaceFitFilter::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out)
{
  try {
    const tagmesh::TriangleMesh model = tagmesh::filterInputMesh(in, "surface fit filter");
    const Eigen::MatrixX3d image = tagmesh::toMatrix(this->ImageLandmarks, "surface fit: image landmarks");
    this->Pass1WasCached = this->HaveCache && this->CachedStride == this->Options.pass1Stride &&
                           samePass1Options(this->CachedPass1Options, this->Options.pass1) &&
                           this->Prepared.model.F == model.F && this->Prepared.model.V == model.V;
    if (!this->Pass1WasCached) {
      this->Prepared = tagmesh::prepareSurfaceFit(model, this->Options);
      this->CachedStride = this->Options.pass1Stride;
      this->CachedPass1Options = this->Options.pass1;
      this->HaveCache = true;
    }
    this->UpdateProgress(0.3);
    this->Fit = tagmesh::fitSurface(this->Prepared, this->ModelLandmarks, image, this->Options, this->BasePlane,
                                    this->Contours);
    this->UpdateProgress(0.9);
    writeStage(in, out, 0, this->Fit.fitted.V);
    writeStage(in, out, 1, this->Fit.pass1.V);
    writeStage(in, out, 2, this->Fit.aligned.V);
    writeStage(in, out, 3, this->Fit.lsd.V);
    this->UpdateProgress(1.0);
  } catch (const std::exception& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

void vtkTagMeshSurfaceFitFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const auto& o = this->Options;
  os << indent << "Pass1Stride: " << o.pass1Stride << "\n"
     << indent << "Pass1: target " << tagmesh::toString(o.pass1.target) << ", weight " << o.pass1.weight
     << ", feature angle " << o.pass1.featureAngle << "\n"
     << indent << "LSD: weight " << o.lsd.weight << ", iterations " << o.lsd.iterations << "\n"
     << indent << "Pass2: weight " << o.pass2.weight << "\n"
     << indent << "Landmarks: " << this->ModelLandmarks.size() << "\n"
     << indent << "Pass1WasCached: " << this->Pass1WasCached << "\n";
}
