#pragma once
// Global similarity as a VTK filter (see Similarity.h): estimated from source (on the
// input) and target landmarks, applied to every vertex.
#include "tagmesh/deformation/Similarity.h"

#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>

class vtkPoints;

class vtkTagMeshGlobalSimilarityFilter : public vtkPolyDataAlgorithm {
public:
  static vtkTagMeshGlobalSimilarityFilter* New();
  vtkTypeMacro(vtkTagMeshGlobalSimilarityFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetSourceLandmarks(vtkPoints* points);
  void SetTargetLandmarks(vtkPoints* points);
  /// The similarity of the last update.
  const tagmesh::Similarity& GetSimilarity() const { return this->Result; }

protected:
  vtkTagMeshGlobalSimilarityFilter() = default;
  ~vtkTagMeshGlobalSimilarityFilter() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTagMeshGlobalSimilarityFilter(const vtkTagMeshGlobalSimilarityFilter&) = delete;
  void operator=(const vtkTagMeshGlobalSimilarityFilter&) = delete;

  vtkSmartPointer<vtkPoints> Source, Target;
  tagmesh::Similarity Result;
};
