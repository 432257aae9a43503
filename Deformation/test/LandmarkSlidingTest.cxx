// Landmark sliding (LandmarkSliding.h) on a sphere whose image landmarks lie on a larger
// concentric sphere, each turned about the axis one way or the other: the pairs are off
// along the surface, as pairs sampled at equal arc-length fractions are (a common turn would
// be a similarity, which LSD reproduces anyway). Sliding must take out most of the
// tangential offset, leave pairs that agree up to a similarity where they are, and make LSD
// through the slid pairs closer to the true sphere than through the original ones.
#include "tagmesh/deformation/ConstrainedLaplacian.h"
#include "tagmesh/deformation/LandmarkSliding.h"
#include "tagmesh/deformation/LaplacianSurfaceDeformation.h"
#include "tagmesh/deformation/MeshConnectivity.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/test/Shapes.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <iostream>

using namespace tagmesh;

namespace {

struct TurnedSphere {
  TriangleMesh mesh = test::icosphere(3, 10.0);
  std::shared_ptr<const MeshConnectivity> c = MeshConnectivity::build(mesh.F, mesh.V.rows());
  std::vector<SurfacePoint> landmarks;
  Eigen::MatrixX3d points; ///< the landmarks on the model

  TurnedSphere()
  {
    for (Eigen::Index f = 0; f < mesh.F.rows(); f += 23)
      landmarks.push_back(SurfacePoint::inTriangle(static_cast<int>(f), 1.0 / 3, 1.0 / 3));
    points = surfacePointPositions(landmarks, mesh);
  }
  /// Each landmark turned by +angle or -angle (alternately) about z and moved out to `radius`.
  Eigen::MatrixX3d turned(double angle, double radius) const
  {
    Eigen::MatrixX3d T(points.rows(), 3);
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      const Eigen::Matrix3d R = Eigen::AngleAxisd(i % 2 ? angle : -angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      T.row(i) = (radius * (R * points.row(i).transpose()).normalized()).transpose();
    }
    return T;
  }
  /// Mean tangential part (about the sphere's normal) of target - point.
  static double meanTangential(const Eigen::MatrixX3d& P, const Eigen::MatrixX3d& T)
  {
    double s = 0;
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      const Eigen::Vector3d n = P.row(i).transpose().normalized(), d = (T.row(i) - P.row(i)).transpose();
      s += (d - d.dot(n) * n).norm();
    }
    return s / static_cast<double>(P.rows());
  }
  /// Mean | |v| - radius | of an LSD through `pts` to `T`.
  double lsdRadiusError(const std::vector<SurfacePoint>& pts, const Eigen::MatrixX3d& T, double radius) const
  {
    const ConstrainedLaplacian system(c, mesh, pts, 100.0, "LSD");
    LsdOptions o;
    o.iterations = 0;
    const Eigen::MatrixX3d V = laplacianSurfaceDeformation(mesh, system, T, o);
    return (V.rowwise().norm().array() - radius).abs().mean();
  }
};

} // namespace

TEST(LandmarkSliding, TakesOutTheTangentialOffsetAndBringsLsdCloser)
{
  const TurnedSphere s;
  const Eigen::MatrixX3d T = s.turned(0.12, 10.5);
  const double before = TurnedSphere::meanTangential(s.points, T);
  ASSERT_GT(before, 0.6);
  const std::vector<SurfacePoint> slid = slideLandmarks(s.mesh, s.c, s.landmarks, T);
  const Eigen::MatrixX3d P = surfacePointPositions(slid, s.mesh);
  const double after = TurnedSphere::meanTangential(P, T);
  EXPECT_LT(after, 0.4 * before) << "before " << before << " after " << after; // measured 0.33
  // Every slid point stays within the radius of where it was, and no point that moved is
  // within half an edge of another (the icosphere's edges are about 1.9 mm).
  EXPECT_LE((P - s.points).rowwise().norm().maxCoeff(), SlidingOptions{}.radius + 1e-9);
  double edge = 0;
  for (const Eigen::Vector2i& e : s.c->edges)
    edge += (s.mesh.V.row(e[0]) - s.mesh.V.row(e[1])).norm() / static_cast<double>(s.c->edges.size());
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    for (Eigen::Index j = i + 1; j < P.rows(); ++j)
      if ((P.row(i) - s.points.row(i)).norm() > 0 || (P.row(j) - s.points.row(j)).norm() > 0)
        EXPECT_GE((P.row(i) - P.row(j)).norm(), 0.5 * edge - 1e-9) << i << " " << j;
  const double errOriginal = s.lsdRadiusError(s.landmarks, T, 10.5), errSlid = s.lsdRadiusError(slid, T, 10.5);
  EXPECT_LT(errSlid, 0.5 * errOriginal) << "original " << errOriginal << " slid " << errSlid;
  std::cout << "tangential offset " << before << " -> " << after << " mm, LSD radius error " << errOriginal << " -> "
            << errSlid << " mm\n";
}

TEST(LandmarkSliding, PairsRelatedByASimilarityStayWhereTheyAre)
{
  const TurnedSphere s;
  // A scaled, turned and shifted copy: the soft LSD reproduces it, so nothing slides.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Eigen::MatrixX3d T = (1.2 * s.points * R.transpose()).rowwise() + Eigen::RowVector3d(4, -2, 7);
  TriangleMesh moved = s.mesh;
  moved.V = (1.2 * s.mesh.V * R.transpose()).rowwise() + Eigen::RowVector3d(4, -2, 7);
  const std::vector<SurfacePoint> slid = slideLandmarks(moved, s.c, s.landmarks, T);
  EXPECT_LT((surfacePointPositions(slid, moved) - T).rowwise().norm().maxCoeff(), 1e-6);
}

TEST(LandmarkSliding, RefusesMismatchedCountsAndBadOptions)
{
  const TurnedSphere s;
  EXPECT_THROW(slideLandmarks(s.mesh, s.c, s.landmarks, s.points.topRows(2)), Error);
  SlidingOptions o;
  o.softWeight = 0;
  EXPECT_THROW(slideLandmarks(s.mesh, s.c, s.landmarks, s.points, o), Error);
  Eigen::MatrixX3d nan = s.points;
  nan(0, 0) = std::nan("");
  EXPECT_THROW(slideLandmarks(s.mesh, s.c, s.landmarks, nan), Error);
}
