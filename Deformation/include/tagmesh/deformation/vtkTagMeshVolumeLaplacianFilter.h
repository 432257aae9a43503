#pragma once
// Volumetric Laplacian deformation as a VTK filter (see VolumeLaplacianDeformation.h): the
// input tetrahedral grid with its constrained vertices at their targets and the others
// following. The factorisation is kept between updates while the mesh, the constrained ids,
// the order and the dual cells stay the same, so changing only the targets (a drag) costs
// one re-solve.
#include "tagmesh/deformation/VolumeLaplacianDeformation.h"

#include <vtkSmartPointer.h>
#include <vtkUnstructuredGridAlgorithm.h>

#include <memory>

class vtkPoints;

class vtkTagMeshVolumeLaplacianFilter : public vtkUnstructuredGridAlgorithm {
public:
  static vtkTagMeshVolumeLaplacianFilter* New();
  vtkTypeMacro(vtkTagMeshVolumeLaplacianFilter, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetMacro(BiLaplacian, bool);
  vtkGetMacro(BiLaplacian, bool);
  vtkBooleanMacro(BiLaplacian, bool);
  vtkSetMacro(BarycentricCells, bool);
  vtkGetMacro(BarycentricCells, bool);
  vtkBooleanMacro(BarycentricCells, bool);

  /// Constrained vertex ids (handles and fixed ones) and their targets, one point per id.
  void SetConstraints(const std::vector<int>& ids, vtkPoints* targets);
  /// How many factorisations RequestData has made (to check that drags reuse one).
  int GetFactorizations() const { return this->Factorizations; }

protected:
  vtkTagMeshVolumeLaplacianFilter() = default;
  ~vtkTagMeshVolumeLaplacianFilter() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTagMeshVolumeLaplacianFilter(const vtkTagMeshVolumeLaplacianFilter&) = delete;
  void operator=(const vtkTagMeshVolumeLaplacianFilter&) = delete;

  bool BiLaplacian = true;
  bool BarycentricCells = false;
  std::vector<int> Ids;
  vtkSmartPointer<vtkPoints> Targets;
  // The factored system and what it was built for.
  std::unique_ptr<tagmesh::VolumeLaplacianDeformation> System;
  vtkMTimeType SystemInputTime = 0;
  bool SystemBi = false, SystemBarycentric = false;
  int Factorizations = 0;
};
