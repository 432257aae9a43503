// Grayscale-texture deformation on analytic cases: the camera projection against vtkCamera's,
// the polygon mask's pixel count, the blurs' analytic properties, bilinear sampling, the
// luminance of a colour mask, and the acceptance of the method: weight 0 -> no move, weight 1
// -> exactly D, a displacement field no steeper than the blur allows, hidden vertices still.
#include "tagmesh/deformation/ScreenMask.h"
#include "tagmesh/deformation/TextureDeformation.h"
#include "tagmesh/deformation/ViewCamera.h"
#include "tagmesh/deformation/VisibleVertices.h"
#include "tagmesh/deformation/vtkTagMeshTextureDeformationFilter.h"
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/segmentation/Error.h"

#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <Eigen/Geometry>

#include <cmath>

using namespace tagmesh;
using tagmesh::test::errorOf;
using tagmesh::test::tempDir;

namespace {

/// An n x n vertex grid over [-h, h]^2 in the plane z = z0, facing +z.
TriangleMesh grid(int n, double h, double z0 = 0)
{
  TriangleMesh m;
  m.V.resize(n * n, 3);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      m.V.row(j * n + i) << -h + 2 * h * i / (n - 1), -h + 2 * h * j / (n - 1), z0;
  m.F.resize(2 * (n - 1) * (n - 1), 3);
  int f = 0;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i;
      m.F.row(f++) << a, a + 1, a + n + 1;
      m.F.row(f++) << a, a + n + 1, a + n;
    }
  return m;
}

TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b)
{
  TriangleMesh m;
  m.V.resize(a.V.rows() + b.V.rows(), 3);
  m.V << a.V, b.V;
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F << a.F, (b.F.array() + static_cast<int>(a.V.rows())).matrix();
  return m;
}

ViewCamera frontCamera()
{
  ViewCamera c;
  c.position = {0, 0, 5};
  c.focalPoint = {0, 0, 0};
  c.viewUp = {0, 1, 0};
  c.viewAngleDeg = 30;
  c.width = 320;
  c.height = 240;
  return c;
}

} // namespace

TEST(ViewCamera, MatchesVtkCamera)
{
  ViewCamera c;
  c.position = {0.33, -0.12, -0.26};
  c.focalPoint = {0.05, -0.13, -0.06};
  c.viewUp = {-0.02, 1.0, 0.03};
  c.viewAngleDeg = 27;
  c.width = 640;
  c.height = 400;
  vtkNew<vtkCamera> v;
  v->SetPosition(c.position.data());
  v->SetFocalPoint(c.focalPoint.data());
  v->SetViewUp(c.viewUp.data());
  v->SetViewAngle(c.viewAngleDeg);
  v->SetClippingRange(0.01, 10);
  const double aspect = static_cast<double>(c.width) / c.height;
  vtkMatrix4x4* view = v->GetViewTransformMatrix();
  const Eigen::Matrix4d mine = viewMatrix(c);
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(mine(r, k), view->GetElement(r, k), 1e-12);
  // vtkCamera's projection maps the clipping range to [-1, 1] (near, far); ours with the same range.
  vtkMatrix4x4* proj = v->GetProjectionTransformMatrix(aspect, -1, 1);
  const Eigen::Matrix4d p = projectionMatrix(c, 0.01, 10);
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(p(r, k), proj->GetElement(r, k), 1e-9) << r << "," << k;
  Eigen::MatrixX3d P(3, 3);
  P << 0.06, -0.20, 0.0, 0.0, -0.05, -0.11, 0.1, -0.13, -0.05;
  Eigen::Matrix4d model = Eigen::Matrix4d::Identity();
  model.block<3, 3>(0, 0) = Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  model.block<3, 1>(0, 3) = Eigen::Vector3d(0.01, -0.02, 0.005);
  const TextureProjection t = projectToTexture(P, c, model);
  vtkMatrix4x4* all = v->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector4d w = model * Eigen::Vector4d(P(i, 0), P(i, 1), P(i, 2), 1);
    double in[4] = {w.x(), w.y(), w.z(), 1}, out[4];
    all->MultiplyPoint(in, out);
    EXPECT_NEAR(t.texture(i, 0), 0.5 * (out[0] / out[3] + 1), 1e-12);
    EXPECT_NEAR(t.texture(i, 1), 0.5 * (out[1] / out[3] + 1), 1e-12);
    EXPECT_NEAR(t.depth(i), out[3], 1e-12); // w of clip coordinates = distance in front
  }
}

TEST(ViewCamera, RefusesBadCameras)
{
  ViewCamera c = frontCamera();
  c.focalPoint = c.position;
  EXPECT_NE(errorOf([&] { validateCamera(c); }).find("coincide"), std::string::npos);
  c = frontCamera();
  c.viewUp = {0, 0, 1};
  EXPECT_NE(errorOf([&] { validateCamera(c); }).find("view up"), std::string::npos);
  c = frontCamera();
  c.viewAngleDeg = 180;
  EXPECT_NE(errorOf([&] { validateCamera(c); }).find("view angle"), std::string::npos);
  c = frontCamera();
  c.width = 0;
  EXPECT_NE(errorOf([&] { validateCamera(c); }).find("window size"), std::string::npos);
  c = frontCamera();
  c.position.x() = std::nan("");
  EXPECT_NE(errorOf([&] { validateCamera(c); }).find("finite"), std::string::npos);
}

TEST(ScreenMask, PolygonCoversItsPixels)
{
  // OpenCV's fill includes the outline: a 20 x 10 pixel rectangle on pixel borders gives the
  // 21 x 11 pixels whose centres lie within half a pixel of it.
  const FloatImage m = polygonMask({{10, 10}, {30, 10}, {30, 20}, {10, 20}}, 64, 48);
  double sum = 0;
  for (float x : m.data)
    sum += x;
  EXPECT_EQ(sum, 231);
  EXPECT_EQ(m.at(10, 10), 1.f);
  EXPECT_EQ(m.at(30, 20), 1.f);
  EXPECT_EQ(m.at(9, 10), 0.f);
  EXPECT_EQ(m.at(31, 19), 0.f);
  EXPECT_EQ(m.at(29, 21), 0.f);
  EXPECT_EQ(m.at(20, 9), 0.f);
  // A triangle: area within the pixels along its edges.
  const FloatImage t = polygonMask({{5.3, 4.1}, {60.2, 9.7}, {20.8, 44.6}}, 64, 48);
  double area = 0.5 * std::abs((60.2 - 5.3) * (44.6 - 4.1) - (9.7 - 4.1) * (20.8 - 5.3)), st = 0;
  for (float x : t.data)
    st += x;
  EXPECT_NEAR(st, area, 0.5 * (55.2 + 41.5 + 52.5)); // half a pixel along the perimeter
  EXPECT_NE(errorOf([] { polygonMask({{1, 1}, {2, 2}}, 10, 10); }).find("at least 3"), std::string::npos);
  EXPECT_NE(errorOf([] { polygonMask({{1, 1}, {2, 2}, {std::nan(""), 3}}, 10, 10); }).find("polygon vertex"),
            std::string::npos);
}

TEST(ScreenMask, BlursKeepTheirAnalyticProperties)
{
  const FloatImage m = polygonMask({{60, 50}, {140, 50}, {140, 110}, {60, 110}}, 200, 160);
  double mass = 0;
  for (float x : m.data)
    mass += x;
  for (MaskBlur b : {MaskBlur::Mean, MaskBlur::Gaussian}) {
    const FloatImage w = blurMask(m, b, 13, 3);
    double s = 0, steepest = 0;
    for (float x : w.data)
      s += x;
    EXPECT_NEAR(s, mass, 1e-3 * mass) << maskBlurName(b); // normalised kernels, far from the border
    EXPECT_EQ(w.at(100, 80), 1.f) << maskBlurName(b);    // 40 px inside: exactly 1
    EXPECT_EQ(w.at(5, 5), 0.f) << maskBlurName(b);       // 3 passes reach 18 px: exactly 0
    for (int v = 0; v < w.rows; ++v)
      for (int u = 0; u + 1 < w.columns; ++u)
        steepest = std::max(steepest, static_cast<double>(std::abs(w.at(u + 1, v) - w.at(u, v))));
    if (b == MaskBlur::Mean)
      EXPECT_LE(steepest, 1.0 / 13 + 1e-6); // a box blur of a step rises by at most 1/k per pixel
  }
  // One mean pass of a step: the ramp 1/13 per pixel across the edge.
  const FloatImage once = blurMask(m, MaskBlur::Mean, 13, 1);
  EXPECT_NEAR(once.at(60, 80), 7.0 / 13, 1e-6);
  EXPECT_NEAR(once.at(59, 80), 6.0 / 13, 1e-6);
  // The median of a binary mask stays binary: a sharp edge, corners rounded off.
  for (float x : blurMask(m, MaskBlur::Median, 13, 20).data)
    EXPECT_TRUE(x == 0.f || x == 1.f);
  const FloatImage med = blurMask(m, MaskBlur::Median, 13, 5);
  EXPECT_EQ(med.at(60, 80), 1.f);
  EXPECT_EQ(med.at(59, 80), 0.f);
  EXPECT_EQ(med.at(60, 50), 0.f); // the corner is gone
  EXPECT_NE(errorOf([&] { blurMask(m, MaskBlur::Mean, 12, 1); }).find("odd"), std::string::npos);
  EXPECT_NE(errorOf([] { parseMaskBlur("box"); }).find("unknown kind 'box'"), std::string::npos);
}

TEST(ScreenMask, SamplesBilinearlyAtTextureCoordinates)
{
  FloatImage ramp(50, 40);
  for (int v = 0; v < 40; ++v)
    for (int u = 0; u < 50; ++u)
      ramp.at(u, v) = static_cast<float>(0.01 * u + 0.02 * v);
  // Texture (s, t): pixel column s * 50 - 0.5, row (1 - t) * 40 - 0.5 (t up, rows down).
  for (double s : {0.1, 0.37, 0.8})
    for (double t : {0.2, 0.55, 0.9}) {
      const double u = s * 50 - 0.5, v = (1 - t) * 40 - 0.5;
      EXPECT_NEAR(sampleAtTexture(ramp, s, t), 0.01 * u + 0.02 * v, 1e-6);
    }
  EXPECT_EQ(sampleAtTexture(ramp, -0.01, 0.5), 0);
  EXPECT_EQ(sampleAtTexture(ramp, 0.5, 1.01), 0);
}

TEST(ScreenMask, ColourMaskIsLuminance)
{
  const auto dir = tempDir("colour-mask");
  std::filesystem::create_directories(dir);
  cv::Mat bgr(4, 6, CV_8UC3, cv::Scalar(30, 120, 200)); // B, G, R
  const auto png = dir / "mask.png";
  ASSERT_TRUE(cv::imwrite(png.string(), bgr));
  const FloatImage m = readMaskImage(png);
  ASSERT_EQ(m.columns, 6);
  ASSERT_EQ(m.rows, 4);
  EXPECT_NEAR(m.at(3, 2), (0.299 * 200 + 0.587 * 120 + 0.114 * 30) / 255, 1e-6);
  EXPECT_NE(errorOf([&] { readMaskImage(dir / "none.png"); }).find("no such file"), std::string::npos);
}

TEST(TextureDeformation, ZeroStaysOneMovesByDContinuousBetween)
{
  const TriangleMesh plane = grid(121, 1.0);
  const ViewCamera c = frontCamera();
  // The polygon around the middle of the window, in window pixels.
  const FloatImage mask = polygonMask({{110, 70}, {210, 80}, {200, 170}, {120, 160}}, c.width, c.height);
  const FloatImage w = blurMask(mask, MaskBlur::Mean, 13, 1);
  TextureDeformationOptions o;
  o.displacement = {0.02, -0.01, 0.15};
  const TextureDeformation r = textureDeformation(plane, w, c, o);
  const TextureProjection p = projectToTexture(plane.V, c);
  int zero = 0, one = 0;
  for (Eigen::Index i = 0; i < plane.V.rows(); ++i) {
    ASSERT_TRUE(r.visible[i]);
    if (r.weight(i) == 0) {
      ++zero;
      EXPECT_EQ(r.mesh.V.row(i), plane.V.row(i)); // bit for bit
    } else if (r.weight(i) == 1) {
      ++one;
      EXPECT_EQ(r.displacement.row(i), o.displacement.transpose()); // W * D with W = 1: D itself
      EXPECT_EQ(r.mesh.V.row(i), plane.V.row(i) + o.displacement.transpose());
    }
    EXPECT_DOUBLE_EQ(r.weight(i), sampleAtTexture(w, p.texture(i, 0), p.texture(i, 1)));
  }
  EXPECT_GT(zero, 5000);
  EXPECT_GT(one, 300);
  // Continuity: one box pass rises by at most 1/13 per pixel along each axis, so along an
  // edge the weight changes by at most (|dx| + |dy|) / 13 in window pixels.
  for (Eigen::Index f = 0; f < plane.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = plane.F(f, k), b = plane.F(f, (k + 1) % 3);
      const double dx = std::abs(p.texture(a, 0) - p.texture(b, 0)) * c.width;
      const double dy = std::abs(p.texture(a, 1) - p.texture(b, 1)) * c.height;
      EXPECT_LE(std::abs(r.weight(a) - r.weight(b)), (dx + dy) / 13 + 1e-6);
    }
  const TextureDeformationMeasures m = measureTextureDeformation(plane, r, o.displacement.norm());
  EXPECT_NEAR(m.maxDisplacement, o.displacement.norm(), 1e-12);
  EXPECT_GT(m.maxGradient, 0);
}

TEST(TextureDeformation, HiddenVerticesStayUnlessAsked)
{
  // Two parallel squares one behind the other; the back one is hidden.
  const TriangleMesh both = merged(grid(41, 1.0, 0.0), grid(41, 1.0, -1.0));
  const ViewCamera c = frontCamera();
  const FloatImage w(c.width, c.height, 1.f);
  TextureDeformationOptions o;
  o.displacement = {0, 0, 0.1};
  const TextureDeformation seen = textureDeformation(both, w, c, o);
  const Eigen::Index n = 41 * 41;
  for (Eigen::Index i = 0; i < 2 * n; ++i) {
    EXPECT_EQ(seen.visible[i], i < n) << i;
    EXPECT_EQ(seen.weight(i), i < n ? 1.0 : 0.0);
  }
  o.visibleOnly = false;
  const TextureDeformation all = textureDeformation(both, w, c, o);
  EXPECT_EQ(all.weight.minCoeff(), 1.0);
}

TEST(TextureDeformation, AlongNormalRaisesTowardsTheViewer)
{
  TriangleMesh plane = grid(31, 1.0);
  plane.F.col(1).swap(plane.F.col(2)); // normals now point away from the camera
  const ViewCamera c = frontCamera();
  const FloatImage w(c.width, c.height, 1.f);
  TextureDeformationOptions o;
  o.alongNormal = true;
  o.magnitude = 0.05;
  const TextureDeformation r = textureDeformation(plane, w, c, o);
  for (Eigen::Index i = 0; i < plane.V.rows(); ++i)
    EXPECT_NEAR(r.mesh.V(i, 2), 0.05, 1e-12); // towards the camera at +z, whatever the winding
}

TEST(TextureDeformation, RefusesBadInput)
{
  const ViewCamera c = frontCamera();
  const FloatImage w(c.width, c.height, 1.f);
  TextureDeformationOptions o;
  EXPECT_NE(errorOf([&] { textureDeformation(TriangleMesh{}, w, c, o); }).find("empty"), std::string::npos);
  TriangleMesh bad = grid(3, 1.0);
  bad.V(4, 1) = std::nan("");
  EXPECT_NE(errorOf([&] { textureDeformation(bad, w, c, o); }).find("non-finite"), std::string::npos);
  EXPECT_NE(errorOf([&] { textureDeformation(grid(3, 1.0), FloatImage{}, c, o); }).find("weight image"),
            std::string::npos);
  o.displacement.x() = std::numeric_limits<double>::infinity();
  EXPECT_NE(errorOf([&] { textureDeformation(grid(3, 1.0), w, c, o); }).find("displacement"), std::string::npos);
}

TEST(TextureDeformation, FilterMatchesTheFunction)
{
  const TriangleMesh plane = grid(21, 1.0);
  const ViewCamera c = frontCamera();
  const FloatImage w = blurMask(polygonMask({{100, 60}, {220, 60}, {160, 180}}, c.width, c.height), MaskBlur::Gaussian, 13, 5);
  TextureDeformationOptions o;
  o.displacement = {0, 0.03, 0.1};
  const TextureDeformation r = textureDeformation(plane, w, c, o);
  vtkNew<vtkTagMeshTextureDeformationFilter> f;
  f->SetInputData(toPolyData(plane));
  f->SetCamera(c);
  f->SetWeightImage(w);
  f->SetDisplacement(0, 0.03, 0.1);
  f->Update();
  const TriangleMesh out = toTriangleMesh(f->GetOutput(), "filter output");
  EXPECT_LE((out.V - r.mesh.V).cwiseAbs().maxCoeff(), 1e-12);
  auto* arr = f->GetOutput()->GetPointData()->GetArray("weight");
  ASSERT_NE(arr, nullptr);
  for (Eigen::Index i = 0; i < plane.V.rows(); ++i)
    EXPECT_EQ(arr->GetTuple1(i), r.weight(i));
}
