#include "tagmesh/phantom/GenericModel.h"

#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/MeshMeasures.h"
#include "tagmesh/segmentation/Error.h"

#include <vtkCleanPolyData.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyDataNormals.h>
#include <vtkQuadricDecimation.h>
#include <vtkTriangleFilter.h>
#include <vtkDoubleArray.h>

#include <algorithm>
#include <cmath>

namespace tagmesh::phantom {

TriangleMesh makeGenericModel(const LVShape& shape, int targetVertices)
{
  if (targetVertices < 200 || targetVertices > 200000)
    throw Error("generic model: vertex count must be 200 to 200000, found " + std::to_string(targetVertices));
  // Signed level in mm (negative inside the myocardium): the shell as max of three solids.
  const double h = 1.0;
  const double rMax = shape.epi.b + 6, zMin = shape.apexZ() - 6, zMax = shape.baseZ + 6;
  const int nx = static_cast<int>(std::ceil(2 * rMax / h)) + 1, nz = static_cast<int>(std::ceil((zMax - zMin) / h)) + 1;
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(nx, nx, nz);
  img->SetOrigin(-rMax, -rMax, zMin);
  img->SetSpacing(h, h, h);
  auto values = vtkSmartPointer<vtkDoubleArray>::New();
  values->SetNumberOfTuples(static_cast<vtkIdType>(nx) * nx * nz);
  vtkIdType id = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < nx; ++j)
      for (int i = 0; i < nx; ++i) {
        const double x = -rMax + i * h, y = -rMax + j * h, z = zMin + k * h;
        const double r = std::hypot(x, y);
        const double outEpi = shape.epi.level(r, z) * shape.epi.b;
        const double inEndo = -shape.endo.level(r, z) * shape.endo.b;
        values->SetValue(id++, std::max({outEpi, inEndo, z - shape.baseZ}));
      }
  img->GetPointData()->SetScalars(values);

  auto surf = vtkSmartPointer<vtkFlyingEdges3D>::New();
  surf->SetInputData(img);
  surf->SetValue(0, 0.0);
  surf->ComputeNormalsOff();
  surf->ComputeGradientsOff();
  surf->ComputeScalarsOff();
  auto clean = vtkSmartPointer<vtkCleanPolyData>::New();
  clean->SetInputConnection(surf->GetOutputPort());
  clean->Update();
  const vtkIdType triangles = clean->GetOutput()->GetNumberOfCells();
  // A closed genus-0 surface has F = 2 (V - 2) triangles.
  const double target = 2.0 * (targetVertices - 2);
  auto deci = vtkSmartPointer<vtkQuadricDecimation>::New();
  deci->SetInputConnection(clean->GetOutputPort());
  deci->SetTargetReduction(std::clamp(1.0 - target / static_cast<double>(triangles), 0.0, 0.99));
  deci->VolumePreservationOn();
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputConnection(deci->GetOutputPort());
  normals->ConsistencyOn();
  normals->AutoOrientNormalsOn();
  normals->SplittingOff();
  normals->ComputePointNormalsOff();
  normals->ComputeCellNormalsOff();
  auto tri = vtkSmartPointer<vtkTriangleFilter>::New();
  tri->SetInputConnection(normals->GetOutputPort());
  tri->Update();
  TriangleMesh m = toTriangleMesh(tri->GetOutput(), "generic model");
  if (enclosedVolume(m) < 0) // consistent but inward: turn every triangle
    m.F.col(1).swap(m.F.col(2));
  return m;
}

} // namespace tagmesh::phantom
