#include "tagmesh/deformation/vtkTagMeshLaplacianOptimizationFilter.h"

#include "tagmesh/deformation/vtkTagMeshFilterSupport.h"

#include <vtkObjectFactory.h>
#include <vtkPoints.h>

vtkStandardNewMacro(vtkTagMeshLaplacianOptimizationFilter);

void vtkTagMeshLaplacianOptimizationFilter::SetAnchors(const std::vector<tagmesh::SurfacePoint>& anchors,
                                                       vtkPoints* targets)
{
  this->Anchors = anchors;
  this->AnchorTargets = targets;
  this->Modified();
}

void vtkTagMeshLaplacianOptimizationFilter::ClearAnchors()
{
  this->Anchors.clear();
  this->AnchorTargets = nullptr;
  this->Modified();
}

int vtkTagMeshLaplacianOptimizationFilter::RequestData(vtkInformation*, vtkInformationVector** in,
                                                        vtkInformationVector* out)
{
  try {
    const tagmesh::TriangleMesh mesh = tagmesh::filterInputMesh(in, "LSO filter");
    tagmesh::LsoOptions o;
    o.target = static_cast<tagmesh::LsoTarget>(this->Target);
    o.weight = this->AnchorWeight;
    o.featureAngle = this->FeatureAngle;
    o.anchorFeatures = this->AnchorFeatures;
    o.projectToInput = this->ProjectToInput;
    std::vector<tagmesh::SurfacePoint> anchors = this->Anchors;
    Eigen::MatrixX3d targets;
    if (anchors.empty()) {
      anchors = tagmesh::strideVertices(static_cast<int>(mesh.V.rows()), this->AnchorStride);
      targets = tagmesh::surfacePointPositions(anchors, mesh);
    } else {
      targets = tagmesh::toMatrix(this->AnchorTargets, "LSO filter: anchor targets");
    }
    this->UpdateProgress(0.1);
    tagmesh::setFilterOutput(in, out, tagmesh::laplacianSurfaceOptimization(mesh, anchors, targets, o).V);
    this->UpdateProgress(1.0);
  } catch (const std::exception& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

void vtkTagMeshLaplacianOptimizationFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AnchorStride: " << this->AnchorStride << "\n"
     << indent << "AnchorWeight: " << this->AnchorWeight << "\n"
     << indent << "FeatureAngle: " << this->FeatureAngle << "\n"
     << indent << "AnchorFeatures: " << this->AnchorFeatures << "\n"
     << indent << "ProjectToInput: " << this->ProjectToInput << "\n"
     << indent << "Target: " << tagmesh::toString(static_cast<tagmesh::LsoTarget>(this->Target)) << "\n"
     << indent << "Anchors: " << this->Anchors.size() << "\n";
}
