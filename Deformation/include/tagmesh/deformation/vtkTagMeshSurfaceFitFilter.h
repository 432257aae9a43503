#pragma once
// The 4-filter framework in one VTK filter (see SurfaceFit.h): input = the generic model,
// output port 0 = fitted surface, 1 = after LSO pass 1 (model space), 2 = after the global
// similarity, 3 = after LSD. The pass-1 result is cached and reused while the model and the
// pass-1 options are unchanged (it does not depend on the image).
#include "tagmesh/deformation/SurfaceFit.h"

#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>

#include <optional>

class vtkPoints;

class vtkTagMeshSurfaceFitFilter : public vtkPolyDataAlgorithm {
public:
  static vtkTagMeshSurfaceFitFilter* New();
  vtkTypeMacro(vtkTagMeshSurfaceFitFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Model landmarks (points on the model) and their image targets, same order.
  void SetLandmarks(const std::vector<tagmesh::SurfacePoint>& model, vtkPoints* image);
  void SetOptions(const tagmesh::SurfaceFitOptions& options);
  const tagmesh::SurfaceFitOptions& GetOptions() const { return this->Options; }
  /// Keep the fit below the image's base plane (BasePlaneLimit.h), or not (the default).
  void SetBasePlane(const tagmesh::Plane& base);
  void RemoveBasePlane();
  /// The image slices' contours that LSD pulls the surface's cuts onto (ContourAttraction.h;
  /// none by default: landmarks only).
  void SetContours(const std::vector<tagmesh::PlaneContours>& contours);
  /// Stages of the last update (landmark embedding, similarity).
  const tagmesh::SurfaceFit& GetFit() const { return this->Fit; }
  /// True when the last update reused the cached pass-1 mesh.
  bool GetPass1WasCached() const { return this->Pass1WasCached; }

protected:
  vtkTagMeshSurfaceFitFilter();
  ~vtkTagMeshSurfaceFitFilter() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTagMeshSurfaceFitFilter(const vtkTagMeshSurfaceFitFilter&) = delete;
  void operator=(const vtkTagMeshSurfaceFitFilter&) = delete;

  tagmesh::SurfaceFitOptions Options;
  std::vector<tagmesh::SurfacePoint> ModelLandmarks;
  vtkSmartPointer<vtkPoints> ImageLandmarks;
  std::optional<tagmesh::Plane> BasePlane;
  std::vector<tagmesh::PlaneContours> Contours;
  tagmesh::SurfaceFit Fit;
  // Pass-1 cache: the prepared model, and the options' pass-1 part it was made with.
  tagmesh::PreparedModel Prepared;
  int CachedStride = 0;
  tagmesh::LsoOptions CachedPass1Options;
  bool HaveCache = false;
  bool Pass1WasCached = false;
};
