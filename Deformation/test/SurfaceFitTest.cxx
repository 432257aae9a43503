// The 4-filter framework on the original method's generic model (../shared/data/LV_boundary.vtk)
// with 270 landmark pairs from a known smooth deformation: quality and accuracy against the
// truth, beside the TPS baseline.
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/SurfaceDistance.h"
#include "tagmesh/deformation/SurfaceFit.h"
#include "tagmesh/deformation/ThinPlateSpline.h"
#include "tagmesh/deformation/TriangleQuality.h"
#include "tagmesh/test/LandmarkCase.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

using namespace tagmesh;

namespace {

const std::filesystem::path kModel = std::filesystem::path(TAGMESH_SHARED_DATA_DIR) / "LV_boundary.vtk";

double maxResidual(const TriangleMesh& m, const std::vector<SurfacePoint>& pts, const Eigen::MatrixX3d& targets)
{
  return (surfacePointPositions(pts, m) - targets).rowwise().norm().maxCoeff();
}

} // namespace

class SurfaceFitOnLV : public ::testing::Test {
protected:
  void SetUp() override
  {
    if (!std::filesystem::exists(kModel))
      GTEST_SKIP() << kModel << " absent (../shared/data is only in the developers' and CI checkouts)";
    model = readTriangleMesh(kModel);
    c = test::makeLandmarkCase(model, 270, 2024);
  }
  void checkFit();
  TriangleMesh model;
  test::LandmarkCase c;
};

TEST_F(SurfaceFitOnLV, InputQualityIsTheDocumentedOne)
{
  const QualityStats q = qualityStats(radiusRatios(model));
  EXPECT_NEAR(q.mean, 0.923, 0.001);
  EXPECT_NEAR(q.min, 0.450, 0.001);
}

TEST_F(SurfaceFitOnLV, LsoAloneWith40AnchorsRaisesMeanQuality)
{
  const TriangleMesh p1 = prepareSurfaceFit(model).pass1;
  const QualityStats q = qualityStats(radiusRatios(p1));
  std::cout << "LSO pass 1 (every 70th vertex anchored): mean " << q.mean << ", min " << q.min << "\n";
  EXPECT_GE(q.mean, 0.93);
}

TEST_F(SurfaceFitOnLV, FourFilterFitIsAccurateAndOfHighQuality)
{
  for (std::uint64_t seed : {2024u, 7u, 99u}) {
    SCOPED_TRACE("landmark seed " + std::to_string(seed));
    c = test::makeLandmarkCase(model, 270, seed);
    checkFit();
  }
}

void SurfaceFitOnLV::checkFit()
{
  const SurfaceFit fit = fitSurface(model, c.modelLandmarks, c.imageLandmarks);
  const QualityStats q = qualityStats(radiusRatios(fit.fitted));
  const SurfaceDistanceStats d = surfaceDistance(fit.fitted, c.truth);
  const double res = maxResidual(fit.fitted, fit.landmarks, c.imageLandmarks);
  const TriangleMesh tps = thinPlateSplineWarp(fit.pass1, surfacePointPositions(fit.landmarks, fit.pass1),
                                               c.imageLandmarks);
  const QualityStats qt = qualityStats(radiusRatios(tps));
  const SurfaceDistanceStats dt = surfaceDistance(tps, c.truth);
  std::cout << "4-filter: quality mean " << q.mean << " min " << q.min << "; distance mean " << d.mean
            << " Hausdorff " << d.hausdorff << " mm; landmark residual max " << res << " mm\n"
            << "TPS:      quality mean " << qt.mean << " min " << qt.min << "; distance mean " << dt.mean
            << " Hausdorff " << dt.hausdorff << " mm\n";
  const SurfaceDistanceStats dl = surfaceDistance(fit.lsd, c.truth);
  std::cout << "after LSD: distance mean " << dl.mean << " Hausdorff " << dl.hausdorff << ", quality "
            << qualityStats(radiusRatios(fit.lsd)).mean << "\n";
  EXPECT_GE(q.mean, 0.93);
  EXPECT_GE(q.min, 0.35);
  EXPECT_LE(d.mean, 0.1);
  EXPECT_LE(d.hausdorff, 1.0);
  EXPECT_LE(res, 0.01);
}
