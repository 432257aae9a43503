#pragma once
// LSD as a VTK filter (see LaplacianSurfaceDeformation.h): control points on the input mesh
// (vertices or triangle + barycentric) are moved to target points.
#include "tagmesh/deformation/LaplacianSurfaceDeformation.h"

#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>

class vtkPoints;

class vtkTagMeshLaplacianDeformationFilter : public vtkPolyDataAlgorithm {
public:
  static vtkTagMeshLaplacianDeformationFilter* New();
  vtkTypeMacro(vtkTagMeshLaplacianDeformationFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetMacro(ControlWeight, double);
  vtkGetMacro(ControlWeight, double);
  vtkSetClampMacro(Iterations, int, 0, 100);
  vtkGetMacro(Iterations, int);
  vtkSetMacro(Linearized, bool);
  vtkGetMacro(Linearized, bool);
  vtkBooleanMacro(Linearized, bool);

  void SetControlPoints(const std::vector<tagmesh::SurfacePoint>& controls, vtkPoints* targets);

protected:
  vtkTagMeshLaplacianDeformationFilter() = default;
  ~vtkTagMeshLaplacianDeformationFilter() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTagMeshLaplacianDeformationFilter(const vtkTagMeshLaplacianDeformationFilter&) = delete;
  void operator=(const vtkTagMeshLaplacianDeformationFilter&) = delete;

  double ControlWeight = tagmesh::LsdOptions{}.weight;
  int Iterations = tagmesh::LsdOptions{}.iterations;
  bool Linearized = tagmesh::LsdOptions{}.linearized;
  std::vector<tagmesh::SurfacePoint> Controls;
  vtkSmartPointer<vtkPoints> Targets;
};
