#pragma once
// Grayscale-texture deformation as a VTK filter (see TextureDeformation.h): the input surface
// moved by weight * displacement, the weights from a blurred screen mask seen through a
// camera. The output carries the weights as the point array "weight".
#include "tagmesh/deformation/TextureDeformation.h"

#include <vtkPolyDataAlgorithm.h>

class vtkTagMeshTextureDeformationFilter : public vtkPolyDataAlgorithm {
public:
  static vtkTagMeshTextureDeformationFilter* New();
  vtkTypeMacro(vtkTagMeshTextureDeformationFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetVector3Macro(Displacement, double);
  vtkGetVector3Macro(Displacement, double);
  vtkSetMacro(AlongNormal, bool);
  vtkGetMacro(AlongNormal, bool);
  vtkBooleanMacro(AlongNormal, bool);
  vtkSetMacro(Magnitude, double);
  vtkGetMacro(Magnitude, double);
  vtkSetMacro(VisibleOnly, bool);
  vtkGetMacro(VisibleOnly, bool);
  vtkBooleanMacro(VisibleOnly, bool);

  void SetCamera(const tagmesh::ViewCamera& camera);
  /// The blurred mask (weights in [0, 1], row 0 at the top of the window).
  void SetWeightImage(const tagmesh::FloatImage& weights);

protected:
  vtkTagMeshTextureDeformationFilter() = default;
  ~vtkTagMeshTextureDeformationFilter() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTagMeshTextureDeformationFilter(const vtkTagMeshTextureDeformationFilter&) = delete;
  void operator=(const vtkTagMeshTextureDeformationFilter&) = delete;

  double Displacement[3] = {0, 0, 0};
  bool AlongNormal = false;
  double Magnitude = 0;
  bool VisibleOnly = true;
  tagmesh::ViewCamera Camera;
  tagmesh::FloatImage Weights;
};
