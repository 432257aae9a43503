#pragma once
// LSO as a VTK filter (see LaplacianSurfaceOptimization.h). Anchors are either every n-th
// vertex held where it is (SetAnchorStride), or surface points with targets (SetAnchors).
#include "tagmesh/deformation/LaplacianSurfaceOptimization.h"

#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>

class vtkPoints;

class vtkTagMeshLaplacianOptimizationFilter : public vtkPolyDataAlgorithm {
public:
  static vtkTagMeshLaplacianOptimizationFilter* New();
  vtkTypeMacro(vtkTagMeshLaplacianOptimizationFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Every n-th vertex anchored at its input position (used when no anchors are set). Default 70.
  vtkSetMacro(AnchorStride, int);
  vtkGetMacro(AnchorStride, int);
  vtkSetMacro(AnchorWeight, double);
  vtkGetMacro(AnchorWeight, double);
  vtkSetMacro(FeatureAngle, double);
  vtkGetMacro(FeatureAngle, double);
  /// Creases anchored (true, default) or kept by their targets (see LsoOptions).
  vtkSetMacro(AnchorFeatures, bool);
  vtkGetMacro(AnchorFeatures, bool);
  vtkBooleanMacro(AnchorFeatures, bool);
  vtkSetMacro(ProjectToInput, bool);
  vtkGetMacro(ProjectToInput, bool);
  vtkBooleanMacro(ProjectToInput, bool);
  /// 0: delta = 0, 1: cotangent normals (default), 2: normal-projected uniform Laplacian.
  vtkSetClampMacro(Target, int, 0, 2);
  vtkGetMacro(Target, int);

  /// Anchors on the input mesh and their targets (same count); clears the stride anchors.
  void SetAnchors(const std::vector<tagmesh::SurfacePoint>& anchors, vtkPoints* targets);
  void ClearAnchors();

protected:
  vtkTagMeshLaplacianOptimizationFilter() = default;
  ~vtkTagMeshLaplacianOptimizationFilter() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTagMeshLaplacianOptimizationFilter(const vtkTagMeshLaplacianOptimizationFilter&) = delete;
  void operator=(const vtkTagMeshLaplacianOptimizationFilter&) = delete;

  int AnchorStride = 70;
  double AnchorWeight = tagmesh::LsoOptions{}.weight;
  double FeatureAngle = tagmesh::LsoOptions{}.featureAngle;
  bool AnchorFeatures = tagmesh::LsoOptions{}.anchorFeatures;
  bool ProjectToInput = tagmesh::LsoOptions{}.projectToInput;
  int Target = static_cast<int>(tagmesh::LsoOptions{}.target);
  std::vector<tagmesh::SurfacePoint> Anchors;
  vtkSmartPointer<vtkPoints> AnchorTargets;
};
