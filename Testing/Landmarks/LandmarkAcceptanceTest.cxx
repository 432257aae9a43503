// Paired landmarks from ExampleData's true end-diastolic contours and a generic model, scored
// against what is known exactly: the phantom subject's analytic surfaces and LV axis, the
// model's own triangles, and the sampling rule (even spacing, matching angles).
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/landmarks/ExternalContours.h"
#include "tagmesh/landmarks/LandmarkPairing.h"
#include "tagmesh/phantom/PhantomOptions.h"
#include "tagmesh/phantom/SubjectHeart.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>

namespace fs = std::filesystem;
using namespace tagmesh;

namespace {

const fs::path kStudy = fs::path(TAGMESH_SOURCE_DIR) / "ExampleData/study";
const fs::path kModel = fs::path(TAGMESH_SOURCE_DIR) / "ExampleData/lv_model.vtp";
const fs::path kPaperModel = fs::path(TAGMESH_SHARED_DATA_DIR) / "LV_boundary.vtk";

phantom::SubjectHeart exampleSubject()
{
  const phantom::PhantomOptions o; // ExampleData is the default study (seed 1)
  return phantom::SubjectHeart::make(o.seed, o.variation, o.rrInterval);
}

// Distance from scanner point x to the subject's endo or epi surface at end-diastole, to
// first order: the spheroid's implicit value over its gradient in the generic frame, times
// the largest stretch of the map into the scanner.
double surfaceDistance(const phantom::SubjectHeart& h, const Eigen::Vector3d& x, bool endo)
{
  Eigen::Vector3d X, xed;
  h.scannerToMaterial(x, 0.0, X, xed);
  const phantom::Spheroid& s = endo ? h.shape.endo : h.shape.epi;
  const double r = std::hypot(X.x(), X.y()), phi = std::atan2(X.y(), X.x()), dz = X.z() - s.zc;
  const double f = r * r / (s.b * s.b) + dz * dz / (s.a * s.a) - 1;
  const double g = std::hypot(2 * r / (s.b * s.b), 2 * dz / (s.a * s.a));
  const double stretch = h.scale * std::max(1 + std::abs(h.rho(phi, X.z() * h.axialStretch)), h.axialStretch);
  return std::abs(f) / g * stretch;
}

// Arc-length coordinate along polyline P of the point of P nearest to x.
double arcCoordinate(const Eigen::MatrixX3d& P, const Eigen::Vector3d& x)
{
  double best = 1e300, at = 0, run = 0;
  for (Eigen::Index i = 0; i + 1 < P.rows(); ++i) {
    const Eigen::Vector3d a = P.row(i), b = P.row(i + 1);
    const double len = (b - a).norm();
    const double t = std::clamp((x - a).dot(b - a) / (len * len), 0.0, 1.0);
    const double d = (a + t * (b - a) - x).norm();
    if (d < best) {
      best = d;
      at = run + t * len;
    }
    run += len;
  }
  return at;
}

LandmarkSet exampleLandmarks(const TriangleMesh& model)
{
  return pairLandmarks(groupSliceContours(readContours(kStudy / "truth/contours.csv"), 0), model.V, model.F);
}

double angleAbout(const LVFrame& f, const Eigen::Vector3d& centre, const Eigen::Vector3d& x)
{
  const Eigen::Vector3d d = x - centre;
  return std::atan2(d.dot(f.side()), d.dot(f.reference));
}

void expectEmbeddedOnModel(const LandmarkSet& set, const TriangleMesh& m)
{
  const double size = (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm();
  for (const LandmarkPair& p : set.pairs) {
    ASSERT_GE(p.triangle, 0);
    ASSERT_LT(p.triangle, m.F.rows());
    EXPECT_GE(p.u, -1e-12);
    EXPECT_GE(p.v, -1e-12);
    EXPECT_LE(p.u + p.v, 1 + 1e-12);
    const Eigen::Vector3d q = (1 - p.u - p.v) * m.V.row(m.F(p.triangle, 0)) + p.u * m.V.row(m.F(p.triangle, 1)) +
                              p.v * m.V.row(m.F(p.triangle, 2));
    EXPECT_LE((q - p.model).norm(), 1e-6 * size) << p.id; // embedding reproduces the point, on the surface
  }
}

} // namespace

TEST(LandmarkAcceptance, ImageLandmarksLieOnTheTrueSurfaceEvenlyAndCorrespond)
{
  const TriangleMesh model = readTriangleMesh(kModel);
  const LandmarkSet set = exampleLandmarks(model);
  EXPECT_EQ(set.pairs.size(), 7u * 2 * 16 + 2u * 2 * 12 + 2); // about 270, as in the original method
  const phantom::SubjectHeart h = exampleSubject();
  std::map<std::string, std::vector<const LandmarkPair*>> contours; // "slice label" -> in index order
  for (const LandmarkPair& p : set.pairs) {
    if (p.label == "LA/apex") {
      EXPECT_LE(surfaceDistance(h, p.image, false), 0.05) << p.id;
      continue;
    }
    const bool endo = p.label.find("endo") != std::string::npos;
    EXPECT_LE(surfaceDistance(h, p.image, endo), 0.05) << p.id << " " << p.label << " " << p.slice;
    contours[p.slice + " " + p.label].push_back(&p);
  }
  // Even spacing along each contour, measured on the true contour: consecutive samples
  // within 5 % of their mean arc distance (SA: chords, which at this spacing are within
  // 1 % of the arcs).
  const std::vector<SliceContours> truth = groupSliceContours(readContours(kStudy / "truth/contours.csv"), 0);
  for (const auto& [name, pts] : contours) {
    std::vector<double> d;
    if (name.find("SA/") != std::string::npos) {
      for (std::size_t k = 0; k < pts.size(); ++k)
        d.push_back((pts[(k + 1) % pts.size()]->image - pts[k]->image).norm());
    } else {
      const std::string slice = pts[0]->slice; // (a structured binding cannot be captured in C++17)
      const auto& s = *std::find_if(truth.begin(), truth.end(), [&](const auto& t) { return t.slice == slice; });
      const Eigen::MatrixX3d& P = name.find("endo") != std::string::npos ? s.endo : s.epi;
      for (std::size_t k = 1; k < pts.size(); ++k)
        d.push_back(std::abs(arcCoordinate(P, pts[k]->image) - arcCoordinate(P, pts[k - 1]->image)));
    }
    const double mean = std::accumulate(d.begin(), d.end(), 0.0) / d.size();
    for (double x : d)
      EXPECT_NEAR(x, mean, 0.05 * mean) << name;
  }
  // Correspondence: landmark k of adjacent SA slices at nearly the same angle about the axis.
  const LVFrame& f = set.imageFrame;
  for (const char* label : {"SA/endo", "SA/epi"})
    for (int s = 1; s < 7; ++s) {
      const auto& a = contours["SA0" + std::to_string(s) + " " + label];
      const auto& b = contours["SA0" + std::to_string(s + 1) + " " + label];
      ASSERT_EQ(a.size(), b.size());
      Eigen::Vector3d ca = Eigen::Vector3d::Zero(), cb = Eigen::Vector3d::Zero();
      for (std::size_t k = 0; k < a.size(); ++k) {
        ca += a[k]->image / a.size();
        cb += b[k]->image / b.size();
      }
      for (std::size_t k = 0; k < a.size(); ++k) {
        const double d = std::remainder(angleAbout(f, ca, a[k]->image) - angleAbout(f, cb, b[k]->image), 2 * M_PI);
        EXPECT_LT(std::abs(d) * 180 / M_PI, 5.0) << label << " SA0" << s << " k " << k;
      }
    }
  // The image LV frame against the subject's true axis, base centre and apex.
  EXPECT_GT(f.axis.dot(h.longAxis()), std::cos(2.0 * M_PI / 180));
  EXPECT_LT((f.base - h.translation).norm(), 2.0);
  EXPECT_LT((f.apex() - h.toScanner(Eigen::Vector3d(0, 0, h.apexZ()))).norm(), 3.0);
}

TEST(LandmarkAcceptance, ModelLandmarksAreEmbeddedOnTheModelAndMatchPlanes)
{
  const TriangleMesh model = readTriangleMesh(kModel);
  const LandmarkSet set = exampleLandmarks(model);
  expectEmbeddedOnModel(set, model);
  // ExampleData's model frame: z from apex to base, base plane z = 0, axis x = y = 0.
  EXPECT_GT(set.modelFrame.axis.z(), std::cos(0.5 * M_PI / 180));
  EXPECT_NEAR(set.modelFrame.base.z(), 0.0, 0.5);
  EXPECT_LT(set.modelFrame.base.head<2>().norm(), 0.5);
  // SA model landmarks lie in planes at the image's relative position between base and apex.
  for (const PlaneCorrespondence& pc : set.planes) {
    if (pc.role != SliceRole::SA)
      continue;
    const double level = -(pc.modelPoint - set.modelFrame.base).dot(set.modelFrame.axis) / set.modelFrame.length;
    EXPECT_NEAR(level, pc.relativePosition, 1e-9) << pc.slice;
    for (const LandmarkPair& p : set.pairs)
      if (p.slice == pc.slice)
        EXPECT_NEAR((p.model - pc.modelPoint).dot(pc.modelNormal), 0.0, 1e-9) << p.id;
  }
}

TEST(LandmarkAcceptance, TheOriginalMethodsModelPairsToo)
{
  if (!fs::exists(kPaperModel))
    GTEST_SKIP() << kPaperModel << " is absent (../shared/data is not part of a user's clone)";
  const TriangleMesh model = readTriangleMesh(kPaperModel);
  const LandmarkSet set = exampleLandmarks(model);
  EXPECT_EQ(set.pairs.size(), 274u);
  expectEmbeddedOnModel(set, model);
}

TEST(LandmarkAcceptance, WrittenLandmarksReadBackIdentical)
{
  const TriangleMesh model = readTriangleMesh(kModel);
  const LandmarkSet set = exampleLandmarks(model);
  const fs::path dir = test::tempDir("landmarks-roundtrip");
  fs::create_directories(dir);
  writeLandmarks(set.pairs, dir / "a.csv");
  const auto back = readLandmarks(dir / "a.csv");
  ASSERT_EQ(back.size(), set.pairs.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].id, set.pairs[i].id);
    EXPECT_EQ(back[i].label, set.pairs[i].label);
    EXPECT_EQ(back[i].slice, set.pairs[i].slice);
    EXPECT_EQ(back[i].index, set.pairs[i].index);
    EXPECT_EQ(back[i].triangle, set.pairs[i].triangle);
    EXPECT_LE((back[i].model - set.pairs[i].model).cwiseAbs().maxCoeff(), 5e-7); // 6 decimals
    EXPECT_LE((back[i].image - set.pairs[i].image).cwiseAbs().maxCoeff(), 5e-7);
    EXPECT_LE(std::abs(back[i].u - set.pairs[i].u), 5e-10); // 9 decimals
  }
  writeLandmarks(back, dir / "b.csv");
  auto text = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  EXPECT_EQ(text(dir / "a.csv"), text(dir / "b.csv"));
}

TEST(LandmarkAcceptance, BadContoursAreRefusedNamingTheSliceOrLabel)
{
  const TriangleMesh model = readTriangleMesh(kModel);
  const auto truth = readContours(kStudy / "truth/contours.csv");
  auto frame0 = [&](auto edit) {
    std::vector<ContourPoint> c;
    for (const ContourPoint& p : truth)
      if (p.frame == 0)
        c.push_back(p);
    edit(c);
    return c;
  };
  auto pairing = [&](const std::vector<ContourPoint>& c) {
    return test::errorOf([&] { pairLandmarks(groupSliceContours(c, 0), model.V, model.F); });
  };
  // Fewer than 3 points.
  auto few = frame0([](auto& c) {
    c.erase(std::remove_if(c.begin(), c.end(),
                           [](const ContourPoint& p) { return p.slice == "SA03" && p.label == "endo" && p.index > 1; }),
            c.end());
  });
  EXPECT_NE(pairing(few).find("SA03 endo"), std::string::npos) << pairing(few);
  // Unknown label.
  auto label = frame0([](auto& c) { c[10].label = "rv"; });
  EXPECT_NE(pairing(label).find("'rv'"), std::string::npos) << pairing(label);
  // A slice far beyond the apex: its plane misses the model.
  auto beyond = frame0([](auto& c) {
    for (auto& p : c)
      if (p.slice == "SA07")
        p.x += 60.0 * Eigen::Vector3d(0.611887, -0.417179, -0.671979); // towards the apex
  });
  EXPECT_NE(pairing(beyond).find("SA07"), std::string::npos) << pairing(beyond);
  // An endocardium where the model has no cavity (a slice just past the model's cavity apex).
  auto noCavity = frame0([](auto& c) {
    for (auto& p : c)
      if (p.slice == "SA07")
        p.x += 22.0 * Eigen::Vector3d(0.611887, -0.417179, -0.671979);
  });
  EXPECT_NE(pairing(noCavity).find("SA07"), std::string::npos) << pairing(noCavity);
  // Too few landmarks per contour.
  LandmarkOptions o;
  o.shortAxisPoints = 2;
  EXPECT_NE(test::errorOf([&] { pairLandmarks(groupSliceContours(frame0([](auto&) {}), 0), model.V, model.F, o); })
                .find("at least 3"),
            std::string::npos);
}

TEST(LandmarkAcceptance, ForeignContourTableWithMappingGivesTheSameLandmarks)
{
  // Another tool's table: tab-separated, its own column names and label values, no index.
  const fs::path dir = test::tempDir("landmarks-foreign");
  fs::create_directories(dir);
  {
    std::ofstream t(dir / "contours.tsv");
    t << "Series\tContour\tX_mm\tY_mm\tZ_mm\tPhase\n";
    for (const ContourPoint& p : readContours(kStudy / "truth/contours.csv"))
      if (p.frame == 0)
        t << p.slice << "\t" << (p.label == "endo" ? "LV Endocardium" : "LV Epicardium") << "\t" << formatNumber(p.x.x())
          << "\t" << formatNumber(p.x.y()) << "\t" << formatNumber(p.x.z()) << "\t0\n";
    std::ofstream m(dir / "mapping.json");
    m << R"({"columns": {"x": "X_mm", "y": "Y_mm", "z": "Z_mm", "slice": "Series", "label": "Contour", "frame": "Phase"},
             "labels": {"LV Endocardium": "endo", "LV Epicardium": "epi"}})";
  }
  const TriangleMesh model = readTriangleMesh(kModel);
  const auto foreign = readExternalContours(dir / "contours.tsv", readContourColumns(dir / "mapping.json"));
  const LandmarkSet a = pairLandmarks(groupSliceContours(foreign, 0), model.V, model.F);
  const LandmarkSet b = exampleLandmarks(model);
  ASSERT_EQ(a.pairs.size(), b.pairs.size());
  for (std::size_t i = 0; i < a.pairs.size(); ++i) {
    EXPECT_LE((a.pairs[i].image - b.pairs[i].image).norm(), 1e-5);
    EXPECT_LE((a.pairs[i].model - b.pairs[i].model).norm(), 1e-5);
  }
  // A column the mapping does not name, and a label value it does not cover, are named.
  EXPECT_NE(test::errorOf([&] { readExternalContours(dir / "contours.tsv"); }).find("missing column 'x'"),
            std::string::npos);
  ContourColumns partial = readContourColumns(dir / "mapping.json");
  partial.labels.erase("LV Epicardium");
  EXPECT_NE(test::errorOf([&] { readExternalContours(dir / "contours.tsv", partial); }).find("'LV Epicardium'"),
            std::string::npos);
}
