#pragma once
// A deformation case with known truth, for the Deformation tests and benchmarks: evenly
// spread landmarks on a model (triangle + barycentric, farthest-point among area-weighted
// random surface points) and a known smooth deformation D = similarity o (x + smooth field).
#include "tagmesh/deformation/SurfacePoints.h"
#include "tagmesh/deformation/TriangleMesh.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace tagmesh::test {

struct LandmarkCase {
  std::vector<SurfacePoint> modelLandmarks;
  Eigen::MatrixX3d imageLandmarks; ///< D(model landmark positions)
  TriangleMesh truth;              ///< D applied to every model vertex
};

/// The known deformation: a smooth non-rigid term of amplitude `amplitude` mm (wavelength
/// about 3 model diameters), then rotation `degrees` about a fixed oblique axis, scale, shift.
inline Eigen::Vector3d knownDeformation(const Eigen::Vector3d& x, const Eigen::Vector3d& centre, double size,
                                        double amplitude, double degrees, double scale)
{
  const Eigen::Vector3d p = (x - centre) / size; // about unit size
  const Eigen::Vector3d warp(std::sin(1.7 * p.y() + 0.4) * std::cos(0.9 * p.z()),
                             std::sin(1.3 * p.z() - 0.7) * std::cos(1.1 * p.x()),
                             std::sin(1.5 * p.x() + 0.2) * std::cos(0.8 * p.y()));
  const Eigen::Vector3d y = x - centre + amplitude * warp;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(degrees * M_PI / 180, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  return scale * (R * y) + centre + Eigen::Vector3d(12, -7, 20);
}

inline LandmarkCase makeLandmarkCase(const TriangleMesh& model, int count, std::uint64_t seed, double amplitude = 3.0,
                                     double degrees = 20.0, double scale = 1.1)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  // Area-weighted random surface points.
  std::vector<double> cum(model.F.rows());
  double total = 0;
  for (Eigen::Index f = 0; f < model.F.rows(); ++f) {
    const Eigen::Vector3d a = model.V.row(model.F(f, 0)), b = model.V.row(model.F(f, 1)), c = model.V.row(model.F(f, 2));
    total += 0.5 * (b - a).cross(c - a).norm();
    cum[f] = total;
  }
  std::vector<SurfacePoint> pool;
  for (int k = 0; k < 20 * count; ++k) {
    const int f = static_cast<int>(std::lower_bound(cum.begin(), cum.end(), uni(rng) * total) - cum.begin());
    double u = uni(rng), v = uni(rng);
    if (u + v > 1) {
      u = 1 - u;
      v = 1 - v;
    }
    pool.push_back(SurfacePoint::inTriangle(std::min<int>(f, static_cast<int>(model.F.rows()) - 1), u, v));
  }
  const Eigen::MatrixX3d P = surfacePointPositions(pool, model);
  std::vector<double> d(pool.size(), 1e300);
  LandmarkCase c;
  std::size_t next = 0;
  for (int k = 0; k < count; ++k) {
    c.modelLandmarks.push_back(pool[next]);
    for (std::size_t i = 0; i < pool.size(); ++i)
      d[i] = std::min(d[i], (P.row(i) - P.row(next)).squaredNorm());
    next = static_cast<std::size_t>(std::max_element(d.begin(), d.end()) - d.begin());
  }
  const Eigen::Vector3d centre = model.V.colwise().mean();
  const double size = (model.V.colwise().maxCoeff() - model.V.colwise().minCoeff()).norm();
  auto D = [&](const Eigen::Vector3d& x) { return knownDeformation(x, centre, size, amplitude, degrees, scale); };
  const Eigen::MatrixX3d L = surfacePointPositions(c.modelLandmarks, model);
  c.imageLandmarks.resize(count, 3);
  for (int k = 0; k < count; ++k)
    c.imageLandmarks.row(k) = D(L.row(k).transpose()).transpose();
  c.truth = model;
  for (Eigen::Index i = 0; i < model.V.rows(); ++i)
    c.truth.V.row(i) = D(model.V.row(i).transpose()).transpose();
  return c;
}

} // namespace tagmesh::test
