#include "tagmesh/deformation/vtkTagMeshVolumeLaplacianFilter.h"

#include "tagmesh/deformation/FemExport.h"
#include "tagmesh/deformation/vtkTagMeshFilterSupport.h"
#include "tagmesh/segmentation/Error.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkTagMeshVolumeLaplacianFilter);

void vtkTagMeshVolumeLaplacianFilter::SetConstraints(const std::vector<int>& ids, vtkPoints* targets)
{
  if (ids != this->Ids)
    this->System.reset(); // another constraint set: factor again
  this->Ids = ids;
  this->Targets = targets;
  this->Modified();
}

int vtkTagMeshVolumeLaplacianFilter::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out)
{
  try {
    auto* input = vtkUnstructuredGrid::SafeDownCast(in[0]->GetInformationObject(0)->Get(vtkDataObject::DATA_OBJECT()));
    auto* output = vtkUnstructuredGrid::SafeDownCast(out->GetInformationObject(0)->Get(vtkDataObject::DATA_OBJECT()));
    if (!input || !output)
      throw tagmesh::Error("volume Laplacian filter: the input is not a vtkUnstructuredGrid");
    const tagmesh::TetMesh mesh = tagmesh::toTetMesh(input, "volume Laplacian filter input");
    const Eigen::MatrixX3d targets = tagmesh::toMatrix(this->Targets, "volume Laplacian filter: targets");
    if (targets.rows() != static_cast<Eigen::Index>(this->Ids.size()))
      throw tagmesh::Error("volume Laplacian filter: " + std::to_string(this->Ids.size()) + " constrained ids but " +
                           std::to_string(targets.rows()) + " targets");
    const vtkMTimeType inputTime = input->GetMTime();
    if (!this->System || inputTime != this->SystemInputTime || this->BiLaplacian != this->SystemBi ||
        this->BarycentricCells != this->SystemBarycentric) {
      this->System = std::make_unique<tagmesh::VolumeLaplacianDeformation>(
          mesh, this->Ids, this->BiLaplacian ? tagmesh::LaplacianOrder::Bi : tagmesh::LaplacianOrder::Single,
          this->BarycentricCells ? tagmesh::DualCell::Barycentric : tagmesh::DualCell::Voronoi);
      this->SystemInputTime = inputTime;
      this->SystemBi = this->BiLaplacian;
      this->SystemBarycentric = this->BarycentricCells;
      ++this->Factorizations;
    }
    this->UpdateProgress(0.5);
    const Eigen::MatrixX3d V = this->System->solve(targets);
    output->ShallowCopy(input);
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(V.rows());
    for (Eigen::Index i = 0; i < V.rows(); ++i)
      points->SetPoint(i, V(i, 0), V(i, 1), V(i, 2));
    output->SetPoints(points);
    this->UpdateProgress(1.0);
  } catch (const std::exception& e) {
    this->System.reset();
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

void vtkTagMeshVolumeLaplacianFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BiLaplacian: " << this->BiLaplacian << "\n"
     << indent << "BarycentricCells: " << this->BarycentricCells << "\n"
     << indent << "Constraints: " << this->Ids.size() << "\n"
     << indent << "Factorizations: " << this->Factorizations << "\n";
}
