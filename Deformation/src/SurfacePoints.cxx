#include "tagmesh/deformation/SurfacePoints.h"

#include "tagmesh/segmentation/Error.h"

#include <Eigen/Dense>

#include <algorithm>
#include <limits>

namespace tagmesh {
namespace {

void check(const SurfacePoint& p, std::size_t k, const TriangleMesh& m)
{
  const std::string where = "surface point " + std::to_string(k);
  if (p.triangle < 0) {
    if (p.vertex < 0 || p.vertex >= m.V.rows())
      throw Error(where + ": vertex id " + std::to_string(p.vertex) + " out of range (mesh has " +
                  std::to_string(m.V.rows()) + " vertices)");
    return;
  }
  if (p.triangle >= m.F.rows())
    throw Error(where + ": triangle id " + std::to_string(p.triangle) + " out of range (mesh has " +
                std::to_string(m.F.rows()) + " triangles)");
  constexpr double tol = 1e-9;
  if (!(p.u >= -tol && p.v >= -tol && p.u + p.v <= 1 + tol))
    throw Error(where + ": barycentric coordinates (" + std::to_string(p.u) + ", " + std::to_string(p.v) +
                ") lie outside the triangle");
}

} // namespace

Eigen::SparseMatrix<double> surfacePointMatrix(const std::vector<SurfacePoint>& points, const TriangleMesh& m)
{
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(points.size() * 3);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const SurfacePoint& p = points[k];
    check(p, k, m);
    const int row = static_cast<int>(k);
    if (p.triangle < 0) {
      t.emplace_back(row, p.vertex, 1.0);
    } else {
      t.emplace_back(row, m.F(p.triangle, 0), 1.0 - p.u - p.v);
      t.emplace_back(row, m.F(p.triangle, 1), p.u);
      t.emplace_back(row, m.F(p.triangle, 2), p.v);
    }
  }
  Eigen::SparseMatrix<double> C(static_cast<Eigen::Index>(points.size()), m.V.rows());
  C.setFromTriplets(t.begin(), t.end());
  return C;
}

Eigen::MatrixX3d surfacePointPositions(const std::vector<SurfacePoint>& points, const TriangleMesh& mesh)
{
  return surfacePointMatrix(points, mesh) * mesh.V;
}

SurfacePoint surfacePointIn(const TriangleMesh& m, int f, const Eigen::Vector3d& q)
{
  const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
  Eigen::Matrix<double, 3, 2> E;
  E << b - a, c - a;
  const Eigen::Vector2d uv = (E.transpose() * E).ldlt().solve(E.transpose() * (q - a));
  const double u = std::clamp(uv[0], 0.0, 1.0);
  return SurfacePoint::inTriangle(f, u, std::clamp(uv[1], 0.0, 1.0 - u));
}

std::vector<SurfacePoint> strideVertices(int vertexCount, int stride)
{
  if (stride < 1)
    throw Error("anchor stride must be at least 1, found " + std::to_string(stride));
  std::vector<SurfacePoint> out;
  for (int i = 0; i < vertexCount; i += stride)
    out.push_back(SurfacePoint::atVertex(i));
  return out;
}

std::vector<SurfacePoint> farthestPointVertices(const TriangleMesh& mesh, int count)
{
  const Eigen::Index n = mesh.V.rows();
  if (count < 1 || count > n)
    throw Error("farthest-point anchors: count must be 1 to " + std::to_string(n) + ", found " + std::to_string(count));
  std::vector<double> d(n, std::numeric_limits<double>::infinity());
  std::vector<SurfacePoint> out;
  int next = 0;
  for (int k = 0; k < count; ++k) {
    out.push_back(SurfacePoint::atVertex(next));
    for (Eigen::Index i = 0; i < n; ++i)
      d[i] = std::min(d[i], (mesh.V.row(i) - mesh.V.row(next)).squaredNorm());
    next = static_cast<int>(std::max_element(d.begin(), d.end()) - d.begin());
  }
  return out;
}

} // namespace tagmesh
