#include "tagmesh/deformation/SurfaceDistance.h"

#include "tagmesh/deformation/MeshIO.h"

#include <vtkCellLocator.h>
#include <vtkGenericCell.h>
#include <vtkNew.h>

#include <cmath>

namespace tagmesh {

Eigen::VectorXd vertexToSurfaceDistances(const TriangleMesh& from, const TriangleMesh& to)
{
  auto poly = toPolyData(to);
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(poly);
  locator->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  Eigen::VectorXd d(from.V.rows());
  for (Eigen::Index i = 0; i < from.V.rows(); ++i) {
    double p[3] = {from.V(i, 0), from.V(i, 1), from.V(i, 2)}, q[3], d2;
    vtkIdType cellId;
    int subId;
    locator->FindClosestPoint(p, q, cell, cellId, subId, d2);
    d[i] = std::sqrt(d2);
  }
  return d;
}

SurfaceDistanceStats surfaceDistance(const TriangleMesh& from, const TriangleMesh& to)
{
  const Eigen::VectorXd a = vertexToSurfaceDistances(from, to), b = vertexToSurfaceDistances(to, from);
  SurfaceDistanceStats s;
  s.mean = a.mean();
  s.rms = std::sqrt(a.squaredNorm() / a.size());
  s.hausdorff = std::max(a.maxCoeff(), b.maxCoeff());
  return s;
}

} // namespace tagmesh
