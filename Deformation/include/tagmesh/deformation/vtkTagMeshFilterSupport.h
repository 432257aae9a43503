#pragma once
// Shared plumbing of the TagMesh VTK filters: input checks and writing new vertex positions
// into an output that otherwise shares the input's cells and arrays.
#include "tagmesh/deformation/TriangleMesh.h"

#include <vtkInformationVector.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <Eigen/Core>
#include <vector>

namespace tagmesh {

/// The filter's vtkPolyData input as a TriangleMesh (throws Error naming `filter`).
TriangleMesh filterInputMesh(vtkInformationVector** inputVector, const char* filter);
/// Output = input with vertices replaced by V (double precision points, Modified()).
void setFilterOutput(vtkInformationVector** inputVector, vtkInformationVector* outputVector, const Eigen::MatrixX3d& V);
/// vtkPoints -> N x 3.
Eigen::MatrixX3d toMatrix(vtkPoints* points, const char* what);

} // namespace tagmesh
