#include "tagmesh/deformation/vtkTagMeshTextureDeformationFilter.h"

#include "tagmesh/deformation/vtkTagMeshFilterSupport.h"

#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>

vtkStandardNewMacro(vtkTagMeshTextureDeformationFilter);

void vtkTagMeshTextureDeformationFilter::SetCamera(const tagmesh::ViewCamera& camera)
{
  this->Camera = camera;
  this->Modified();
}

void vtkTagMeshTextureDeformationFilter::SetWeightImage(const tagmesh::FloatImage& weights)
{
  this->Weights = weights;
  this->Modified();
}

int vtkTagMeshTextureDeformationFilter::RequestData(vtkInformation*, vtkInformationVector** in,
                                                     vtkInformationVector* out)
{
  try {
    const tagmesh::TriangleMesh mesh = tagmesh::filterInputMesh(in, "texture deformation filter");
    tagmesh::TextureDeformationOptions o;
    o.displacement = Eigen::Vector3d(this->Displacement[0], this->Displacement[1], this->Displacement[2]);
    o.alongNormal = this->AlongNormal;
    o.magnitude = this->Magnitude;
    o.visibleOnly = this->VisibleOnly;
    const tagmesh::TextureDeformation r = tagmesh::textureDeformation(mesh, this->Weights, this->Camera, o);
    tagmesh::setFilterOutput(in, out, r.mesh.V);
    auto* output = vtkPolyData::SafeDownCast(out->GetInformationObject(0)->Get(vtkDataObject::DATA_OBJECT()));
    vtkNew<vtkDoubleArray> w;
    w->SetName("weight");
    w->SetNumberOfValues(r.weight.size());
    for (Eigen::Index i = 0; i < r.weight.size(); ++i)
      w->SetValue(i, r.weight(i));
    output->GetPointData()->AddArray(w);
  } catch (const std::exception& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

void vtkTagMeshTextureDeformationFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Displacement: " << this->Displacement[0] << " " << this->Displacement[1] << " "
     << this->Displacement[2] << "\n"
     << indent << "AlongNormal: " << this->AlongNormal << " Magnitude: " << this->Magnitude << "\n"
     << indent << "VisibleOnly: " << this->VisibleOnly << "\n"
     << indent << "Weight image: " << this->Weights.columns << " x " << this->Weights.rows << "\n";
}
