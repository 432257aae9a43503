#include "tagmesh/deformation/vtkTagMeshFilterSupport.h"

#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/segmentation/Error.h"

#include <vtkInformation.h>
#include <vtkNew.h>

#include <string>

namespace tagmesh {

TriangleMesh filterInputMesh(vtkInformationVector** inputVector, const char* filter)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  if (!input || input->GetNumberOfPoints() == 0)
    throw Error(std::string(filter) + ": empty input mesh");
  return toTriangleMesh(input, std::string(filter) + " input");
}

void setFilterOutput(vtkInformationVector** inputVector, vtkInformationVector* outputVector, const Eigen::MatrixX3d& V)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->ShallowCopy(input);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(V.rows());
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    pts->SetPoint(i, V(i, 0), V(i, 1), V(i, 2));
  pts->Modified();
  output->SetPoints(pts);
}

Eigen::MatrixX3d toMatrix(vtkPoints* points, const char* what)
{
  if (!points)
    throw Error(std::string(what) + " not set");
  Eigen::MatrixX3d P(points->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
    double p[3];
    points->GetPoint(i, p);
    P.row(i) << p[0], p[1], p[2];
  }
  return P;
}

} // namespace tagmesh
