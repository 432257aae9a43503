// The base-plane limit of LSD (BasePlaneLimit.h) on a sphere whose lower part is stretched
// upwards by its landmarks: LSD alone carries the unconstrained cap beyond the plane; with the
// limit no vertex is beyond it, the landmarks are still met, and a plane the surface never
// reaches changes nothing.
#include "tagmesh/deformation/BasePlaneLimit.h"
#include "tagmesh/deformation/MeshConnectivity.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/test/Shapes.h"

#include <gtest/gtest.h>

using namespace tagmesh;

namespace {

struct StretchedSphere {
  TriangleMesh mesh = test::icosphere(3, 10.0);
  std::shared_ptr<const MeshConnectivity> c = MeshConnectivity::build(mesh.F, mesh.V.rows());
  std::vector<SurfacePoint> landmarks;
  Eigen::MatrixX3d targets;
  Plane top{Eigen::Vector3d(0, 0, 10.0), Eigen::Vector3d::UnitZ()};

  StretchedSphere()
  {
    std::vector<Eigen::Vector3d> t;
    for (Eigen::Index i = 0; i < mesh.V.rows(); i += 5)
      if (mesh.V(i, 2) < 3.0) { // every fifth vertex below z = 3, stretched by 1.3 along z
        landmarks.push_back(SurfacePoint::atVertex(static_cast<int>(i)));
        t.push_back(Eigen::Vector3d(mesh.V(i, 0), mesh.V(i, 1), 1.3 * mesh.V(i, 2) + 3.0));
      }
    targets.resize(static_cast<Eigen::Index>(t.size()), 3);
    for (std::size_t k = 0; k < t.size(); ++k)
      targets.row(static_cast<Eigen::Index>(k)) = t[k].transpose();
  }
  double maxResidual(const Eigen::MatrixX3d& V) const
  {
    TriangleMesh m = mesh;
    m.V = V;
    return (surfacePointPositions(landmarks, m) - targets).rowwise().norm().maxCoeff();
  }
};

} // namespace

TEST(BasePlaneLimit, NoVertexBeyondThePlaneAndTheLandmarksStillMet)
{
  const StretchedSphere s;
  LsdOptions lsd;
  lsd.iterations = 0;
  const ConstrainedLaplacian plain(s.c, s.mesh, s.landmarks, lsd.weight, "LSD");
  const Eigen::MatrixX3d free = laplacianSurfaceDeformation(s.mesh, plain, s.targets, lsd);
  ASSERT_GT(free.col(2).maxCoeff(), 11.0) << "the case must carry the cap beyond the plane without the limit";

  const LimitedDeformation d = laplacianDeformationBelowPlane(s.mesh, s.c, s.landmarks, s.targets, s.top, lsd);
  EXPECT_GT(d.limitedVertices, 0);
  EXPECT_LE(d.V.col(2).maxCoeff(), 10.0 + BaseLimitOptions{}.tolerance);
  EXPECT_LT(s.maxResidual(d.V), 0.01);
  EXPECT_LT(s.maxResidual(free), 0.01);
  // The held vertices sit on the plane; the controls are the landmarks, then the held vertices.
  ASSERT_EQ(d.controls.size(), s.landmarks.size() + static_cast<std::size_t>(d.limitedVertices));
  for (std::size_t k = s.landmarks.size(); k < d.controls.size(); ++k)
    EXPECT_NEAR(d.V(d.controls[k].vertex, 2), 10.0, 0.01);
}

TEST(BasePlaneLimit, APlaneNeverReachedChangesNothing)
{
  const StretchedSphere s;
  LsdOptions lsd;
  const ConstrainedLaplacian plain(s.c, s.mesh, s.landmarks, lsd.weight, "LSD");
  const Eigen::MatrixX3d free = laplacianSurfaceDeformation(s.mesh, plain, s.targets, lsd);
  const Plane far{Eigen::Vector3d(0, 0, 100.0), Eigen::Vector3d::UnitZ()};
  const LimitedDeformation d = laplacianDeformationBelowPlane(s.mesh, s.c, s.landmarks, s.targets, far, lsd);
  EXPECT_EQ(d.limitedVertices, 0);
  EXPECT_EQ(d.rounds, 0);
  EXPECT_EQ((d.V - free).cwiseAbs().maxCoeff(), 0.0);
}

TEST(BasePlaneLimit, RefusesANonUnitNormalAndMismatchedTargets)
{
  const StretchedSphere s;
  const Plane bad{Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 2)};
  EXPECT_THROW(laplacianDeformationBelowPlane(s.mesh, s.c, s.landmarks, s.targets, bad), Error);
  EXPECT_THROW(laplacianDeformationBelowPlane(s.mesh, s.c, s.landmarks, s.targets.topRows(3), s.top), Error);
}
