#include "tagmesh/deformation/vtkTagMeshLaplacianDeformationFilter.h"

#include "tagmesh/deformation/vtkTagMeshFilterSupport.h"

#include <vtkObjectFactory.h>
#include <vtkPoints.h>

vtkStandardNewMacro(vtkTagMeshLaplacianDeformationFilter);

void vtkTagMeshLaplacianDeformationFilter::SetControlPoints(const std::vector<tagmesh::SurfacePoint>& controls,
                                                            vtkPoints* targets)
{
  this->Controls = controls;
  this->Targets = targets;
  this->Modified();
}

int vtkTagMeshLaplacianDeformationFilter::RequestData(vtkInformation*, vtkInformationVector** in,
                                                       vtkInformationVector* out)
{
  try {
    const tagmesh::TriangleMesh mesh = tagmesh::filterInputMesh(in, "LSD filter");
    tagmesh::LsdOptions o;
    o.weight = this->ControlWeight;
    o.iterations = this->Iterations;
    o.linearized = this->Linearized;
    const Eigen::MatrixX3d targets = tagmesh::toMatrix(this->Targets, "LSD filter: control targets");
    this->UpdateProgress(0.1);
    tagmesh::setFilterOutput(in, out, tagmesh::laplacianSurfaceDeformation(mesh, this->Controls, targets, o).V);
    this->UpdateProgress(1.0);
  } catch (const std::exception& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

void vtkTagMeshLaplacianDeformationFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ControlWeight: " << this->ControlWeight << "\n"
     << indent << "Iterations: " << this->Iterations << "\n"
     << indent << "Linearized: " << this->Linearized << "\n"
     << indent << "Controls: " << this->Controls.size() << "\n";
}
