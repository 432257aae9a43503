// The VTK filter classes: same results as the free functions, the pass-1 cache, and errors
// reported through VTK instead of crashes.
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/SurfaceFit.h"
#include "tagmesh/deformation/vtkTagMeshGlobalSimilarityFilter.h"
#include "tagmesh/deformation/vtkTagMeshLaplacianDeformationFilter.h"
#include "tagmesh/deformation/vtkTagMeshLaplacianOptimizationFilter.h"
#include "tagmesh/deformation/vtkTagMeshSurfaceFitFilter.h"
#include "tagmesh/test/Shapes.h"

#include <gtest/gtest.h>

#include <cmath>

#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

using namespace tagmesh;

namespace {

vtkSmartPointer<vtkPoints> toPoints(const Eigen::MatrixX3d& P)
{
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble(); // float points would round the targets
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    pts->InsertNextPoint(P(i, 0), P(i, 1), P(i, 2));
  return pts;
}

Eigen::MatrixX3d pointsOf(vtkPolyData* p) { return toTriangleMesh(p, "filter output").V; }

struct Case {
  TriangleMesh model = test::icosphere(3, 30.0);
  std::vector<SurfacePoint> landmarks;
  Eigen::MatrixX3d image;
  Case()
  {
    for (int f = 0; f < model.F.rows(); f += 23)
      landmarks.push_back(SurfacePoint::inTriangle(f, 0.3, 0.3));
    image = surfacePointPositions(landmarks, model);
    for (Eigen::Index i = 0; i < image.rows(); ++i)
      image.row(i) = 1.2 * image.row(i) + Eigen::RowVector3d(5, 0, -3) + 2.0 * std::sin(0.1 * image(i, 2)) * Eigen::RowVector3d::UnitX();
  }
};

} // namespace

TEST(SurfaceFitFilter, MatchesTheFreeFunctionAndCachesPass1)
{
  const Case c;
  vtkNew<vtkTagMeshSurfaceFitFilter> fit;
  fit->SetInputData(toPolyData(c.model));
  fit->SetLandmarks(c.landmarks, toPoints(c.image));
  fit->Update();
  EXPECT_FALSE(fit->GetPass1WasCached());
  const SurfaceFit expected = fitSurface(c.model, c.landmarks, c.image);
  EXPECT_LT((pointsOf(fit->GetOutput(0)) - expected.fitted.V).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((pointsOf(fit->GetOutput(1)) - expected.pass1.V).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((pointsOf(fit->GetOutput(3)) - expected.lsd.V).cwiseAbs().maxCoeff(), 1e-12);
  // New image landmarks: pass 1 is reused, the result is the same as a fresh computation.
  Eigen::MatrixX3d moved = c.image;
  moved.col(1).array() += 1.5;
  fit->SetLandmarks(c.landmarks, toPoints(moved));
  fit->Update();
  EXPECT_TRUE(fit->GetPass1WasCached());
  EXPECT_LT((pointsOf(fit->GetOutput(0)) - fitSurface(c.model, c.landmarks, moved).fitted.V).cwiseAbs().maxCoeff(),
            1e-12);
  // A base plane through the landmarks' highest point (along y) holds the part beyond it.
  const Plane base = basePlaneThrough(moved, Eigen::Vector3d::UnitY(), moved);
  fit->SetBasePlane(base);
  fit->Update();
  const SurfaceFit limited = fitSurface(c.model, c.landmarks, moved, {}, base);
  EXPECT_LT((pointsOf(fit->GetOutput(3)) - limited.lsd.V).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(limited.baseLimitedVertices, 0);
  EXPECT_EQ(fit->GetFit().baseLimitedVertices, limited.baseLimitedVertices);
  for (Eigen::Index i = 0; i < limited.lsd.V.rows(); ++i)
    ASSERT_LE(base.signedDistance(limited.lsd.V.row(i).transpose()), BaseLimitOptions{}.tolerance);
  // Contours: a circle 1.2 mm outside the image of the model's cut by z = 5, attracting the
  // fit's cut by that plane.
  fit->RemoveBasePlane();
  PlaneContours ring;
  ring.slice = "z=5";
  ring.epi.resize(180, 3);
  for (int k = 0; k < 180; ++k) {
    const double a = 2 * M_PI * k / 180, r = std::sqrt(31.0 * 31.0 - 25.0);
    ring.epi.row(k) << 1.2 * r * std::cos(a) + 5, 1.2 * r * std::sin(a), 1.2 * 5 - 3;
  }
  ring.plane.point = Eigen::Vector3d(5, 0, 1.2 * 5 - 3);
  fit->SetContours({ring});
  fit->Update();
  const SurfaceFit attracted = fitSurface(c.model, c.landmarks, moved, {}, std::nullopt, {ring});
  EXPECT_GT(attracted.contourPoints, 0);
  EXPECT_EQ(fit->GetFit().contourPoints, attracted.contourPoints);
  EXPECT_LT((pointsOf(fit->GetOutput(0)) - attracted.fitted.V).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(StageFilters, ChainedAsOnePipelineGiveTheFourFilterResult)
{
  const Case c;
  const SurfaceFit expected = fitSurface(c.model, c.landmarks, c.image);
  vtkNew<vtkTagMeshLaplacianOptimizationFilter> pass1;
  pass1->SetInputData(toPolyData(c.model));
  vtkNew<vtkTagMeshGlobalSimilarityFilter> global;
  global->SetInputConnection(pass1->GetOutputPort());
  global->SetSourceLandmarks(toPoints(surfacePointPositions(c.landmarks, c.model)));
  global->SetTargetLandmarks(toPoints(c.image));
  vtkNew<vtkTagMeshLaplacianDeformationFilter> lsd;
  lsd->SetInputConnection(global->GetOutputPort());
  lsd->SetControlPoints(expected.landmarks, toPoints(c.image));
  lsd->SetIterations(SurfaceFitOptions::lsdDefaults().iterations);
  vtkNew<vtkTagMeshLaplacianOptimizationFilter> pass2;
  pass2->SetInputConnection(lsd->GetOutputPort());
  pass2->SetAnchors(expected.landmarks, toPoints(c.image));
  pass2->SetAnchorWeight(SurfaceFitOptions::pass2Defaults().weight);
  pass2->SetAnchorFeatures(SurfaceFitOptions::pass2Defaults().anchorFeatures);
  pass2->Update();
  EXPECT_LT((pointsOf(pass2->GetOutput()) - expected.fitted.V).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(StageFilters, BadInputIsAVtkErrorNotACrash)
{
  vtkNew<vtkTagMeshGlobalSimilarityFilter> global;
  global->SetInputData(toPolyData(test::icosphere(1, 1.0)));
  global->GlobalWarningDisplayOff(); // the error is expected; keep the log clean
  global->Update();                  // no landmarks set
  EXPECT_EQ(global->GetOutput()->GetNumberOfPoints(), 0);
  vtkNew<vtkTagMeshLaplacianDeformationFilter> lsd;
  lsd->SetInputData(vtkNew<vtkPolyData>());
  lsd->Update();
  EXPECT_EQ(lsd->GetOutput()->GetNumberOfPoints(), 0);
  global->GlobalWarningDisplayOn();
}
