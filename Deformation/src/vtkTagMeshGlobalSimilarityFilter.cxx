#include "tagmesh/deformation/vtkTagMeshGlobalSimilarityFilter.h"

#include "tagmesh/deformation/vtkTagMeshFilterSupport.h"

#include <vtkObjectFactory.h>
#include <vtkPoints.h>

vtkStandardNewMacro(vtkTagMeshGlobalSimilarityFilter);

void vtkTagMeshGlobalSimilarityFilter::SetSourceLandmarks(vtkPoints* p)
{
  this->Source = p;
  this->Modified();
}

void vtkTagMeshGlobalSimilarityFilter::SetTargetLandmarks(vtkPoints* p)
{
  this->Target = p;
  this->Modified();
}

int vtkTagMeshGlobalSimilarityFilter::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out)
{
  try {
    const tagmesh::TriangleMesh mesh = tagmesh::filterInputMesh(in, "global similarity filter");
    this->Result = tagmesh::estimateSimilarity(tagmesh::toMatrix(this->Source, "global similarity: source landmarks"),
                                               tagmesh::toMatrix(this->Target, "global similarity: target landmarks"));
    tagmesh::setFilterOutput(in, out, this->Result.apply(mesh.V));
  } catch (const std::exception& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

void vtkTagMeshGlobalSimilarityFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Source landmarks: " << (this->Source ? this->Source->GetNumberOfPoints() : 0) << "\n"
     << indent << "Target landmarks: " << (this->Target ? this->Target->GetNumberOfPoints() : 0) << "\n"
     << indent << "Scale: " << this->Result.scale << "\n";
}
