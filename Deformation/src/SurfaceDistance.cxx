#include "tagmesh/deformation/SurfaceDistance.h"

#include "tagmesh/deformation/MeshIO.h"

#include <vtkCellLocator.h>
#include <vtkGenericCell.h>
#include <vtkNew.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>


namespace tagmesh {

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c)
{
  // Voronoi regions of the vertices, edges and face (Ericson, Real-Time Collision Detection 5.1.5).
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
    return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
    return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
    return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
    return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
    return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

namespace {

/// Closest point and its triangle for every row of P.
void closest(const Eigen::MatrixX3d& P, const TriangleMesh& surface, Eigen::MatrixX3d& Q, std::vector<vtkIdType>& cells)
{
  auto poly = toPolyData(surface);
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(poly);
  locator->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  Q.resize(P.rows(), 3);
  cells.resize(P.rows());
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    double p[3] = {P(i, 0), P(i, 1), P(i, 2)}, q[3], d2;
    int subId;
    locator->FindClosestPoint(p, q, cell, cells[i], subId, d2);
    Q.row(i) << q[0], q[1], q[2];
  }
}

} // namespace

Eigen::MatrixX3d closestPointsOnSurface(const Eigen::MatrixX3d& P, const TriangleMesh& surface)
{
  Eigen::MatrixX3d Q;
  std::vector<vtkIdType> cells;
  closest(P, surface, Q, cells);
  return Q;
}

std::vector<SurfacePoint> embedOnSurface(const Eigen::MatrixX3d& P, const TriangleMesh& surface)
{
  Eigen::MatrixX3d Q;
  std::vector<vtkIdType> cells;
  closest(P, surface, Q, cells);
  std::vector<SurfacePoint> out;
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    out.push_back(surfacePointIn(surface, static_cast<int>(cells[i]), Q.row(i).transpose()));
  return out;
}

Eigen::VectorXd vertexToSurfaceDistances(const TriangleMesh& from, const TriangleMesh& to)
{
  return (closestPointsOnSurface(from.V, to) - from.V).rowwise().norm();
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
