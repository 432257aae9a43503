// The phantom's realism options (docs/phantom.md, "Realism options"), each checked as a
// property of the images against the truth: the written files where the option changes
// them, the library (truth contours, noise-free signal) where that is the sharper test.
#include "PhantomTestSupport.h"
#include "tagmesh/test/TestSupport.h"

#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/MeshMeasures.h"
#include "tagmesh/landmarks/PlanarPolygon.h"
#include "tagmesh/phantom/Anatomy.h"
#include "tagmesh/phantom/CoilBias.h"
#include "tagmesh/phantom/ImageSynthesis.h"
#include "tagmesh/phantom/ImagingPlan.h"
#include "tagmesh/phantom/PhantomStudy.h"
#include "tagmesh/phantom/ShellMesh.h"
#include "tagmesh/phantom/TruthContours.h"
#include "tagmesh/segmentation/ContourTable.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/MarkerTable.h"
#include "tagmesh/segmentation/SliceImageIO.h"
#include "tagmesh/segmentation/StudyManifest.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <numeric>
#include <sstream>

namespace fs = std::filesystem;
using namespace tagmesh;
using namespace tagmesh::phantom;
using tagmesh::phantom::fixtures::bilinear;
using tagmesh::phantom::fixtures::distanceToPolygon;
using tagmesh::phantom::fixtures::readAll;
using tagmesh::phantom::fixtures::smallOptions;

namespace {

struct Study {
  fs::path dir;
  StudyManifest manifest;
  std::vector<ContourPoint> contours;
  std::vector<MarkerPoint> markers;
  nlohmann::json subject;
  std::map<std::string, SliceImage> images;
};

Study writeAndRead(const PhantomOptions& o, const std::string& name)
{
  Study s;
  s.dir = test::tempDir("realism-" + name);
  writePhantomStudy(o, s.dir);
  s.manifest = readStudyManifest(s.dir);
  s.contours = readContours(s.dir / "truth/contours.csv");
  s.markers = readMarkers(s.dir / "truth/markers.csv");
  s.subject = nlohmann::json::parse(readAll(s.dir / "truth/subject.json"));
  for (const auto& sl : s.manifest.slices)
    s.images[sl.name] = readSliceVolume(s.dir / sl.file);
  return s;
}

using Key = std::tuple<std::string, int, std::string>; // slice, frame, label
std::map<Key, std::vector<Eigen::Vector3d>> byKey(const std::vector<ContourPoint>& contours)
{
  std::map<Key, std::vector<Eigen::Vector3d>> out;
  for (const auto& c : contours)
    out[{c.slice, c.frame, c.label}].push_back(c.x);
  return out;
}

/// Patient points as slice-plane millimetres (u, v scaled by the spacings).
Eigen::MatrixX2d planeMm(const std::vector<Eigen::Vector3d>& pts, const SliceGeometry& g)
{
  Eigen::MatrixX2d P(pts.size(), 2);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const Eigen::Vector3d p = g.toPixel(pts[k]);
    P.row(k) << p[0] * g.columnSpacing, p[1] * g.rowSpacing;
  }
  return P;
}

Eigen::MatrixX2d planeMm(const TruthContour& c, const SliceGeometry& g)
{
  std::vector<Eigen::Vector3d> pts;
  for (Eigen::Index k = 0; k < c.points.rows(); ++k)
    pts.push_back(c.points.row(k).transpose());
  return planeMm(pts, g);
}

/// Pixel centre (u, v) in slice-plane millimetres.
Eigen::Vector2d pixelMm(const SliceGeometry& g, int u, int v) { return {u * g.columnSpacing, v * g.rowSpacing}; }

Eigen::Vector3d jsonVector(const nlohmann::json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

} // namespace

TEST(PhantomRealism, NonSquareMatrixKeepsThePlannedSliceCentres)
{
  PhantomOptions o = smallOptions(2);
  o.matrix = 80;
  o.matrixRows = 56;
  const Study s = writeAndRead(o, "matrix");
  EXPECT_EQ(s.manifest.generator.at("matrix"), "80");
  EXPECT_EQ(s.manifest.generator.at("matrix_rows"), "56");
  PhantomOptions square = o;
  square.matrixRows = 0;
  const SubjectHeart h = makeSubject(o);
  const ImagingPlan sq = planImaging(h, square);
  for (std::size_t k = 0; k < s.manifest.slices.size(); ++k) {
    const SliceImage& img = s.images.at(s.manifest.slices[k].name);
    EXPECT_EQ(img.geometry.columns, 80);
    EXPECT_EQ(img.geometry.rows, 56);
    ASSERT_EQ(img.frames.at(0).size(), 80u * 56u);
    EXPECT_LT((img.geometry.center() - sq.slices[k].geometry.center()).norm(), 1e-3);
  }
  for (const auto& c : s.contours) {
    EXPECT_GE(c.u, 0.0);
    EXPECT_LE(c.u, 79.0);
    EXPECT_GE(c.v, 0.0);
    EXPECT_LE(c.v, 55.0);
  }
}

TEST(PhantomRealism, MisregistrationShiftsEachSlicesHeartByItsRecordedVector)
{
  PhantomOptions o = smallOptions(4);
  o.matrix = 96;
  o.pixelSize = 1.5;
  const Study plain = writeAndRead(o, "misreg-plain");
  o.misregistration = 5;
  const Study moved = writeAndRead(o, "misreg-moved");
  EXPECT_FALSE(plain.subject.contains("slice_shifts_mm"));
  const auto& shifts = moved.subject.at("slice_shifts_mm");
  ASSERT_EQ(shifts.size(), moved.manifest.slices.size());
  const auto before = byKey(plain.contours), after = byKey(moved.contours);
  ASSERT_EQ(before.size(), after.size());
  double longest = 0;
  for (const auto& sl : moved.manifest.slices) {
    const SliceGeometry& g = moved.images.at(sl.name).geometry;
    const Eigen::Vector3d shift = jsonVector(shifts.at(sl.name));
    longest = std::max(longest, shift.norm());
    EXPECT_LE(shift.norm(), 5.0 + 1e-6) << sl.name;
    EXPECT_LT(std::abs(shift.dot(g.normal())), 1e-5) << sl.name << " shift leaves the plane";
    // The truth is where the heart appears in this slice: the unshifted contours plus the shift.
    for (const auto& [key, pts] : after) {
      if (std::get<0>(key) != sl.name)
        continue;
      const auto& ref = before.at(key);
      ASSERT_EQ(pts.size(), ref.size());
      for (std::size_t i = 0; i < pts.size(); ++i)
        EXPECT_LT((pts[i] - ref[i] - shift).norm(), 2e-4) << sl.name; // CSV keeps 4 decimals
    }
    if (sl.role != SliceRole::SA)
      continue;
    // The image agrees: the blood pool's centroid (bright pixels in one region around both
    // cavities, at the last frame where blood tags are gone) moves by the shift.
    const int frame = 2;
    const auto endoA = planeMm(before.at({sl.name, frame, "endo"}), g), endoB = planeMm(after.at({sl.name, frame, "endo"}), g);
    auto centroid = [&](const SliceImage& img) {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      double w = 0;
      for (int v = 0; v < g.rows; ++v)
        for (int u = 0; u < g.columns; ++u) {
          const Eigen::Vector2d p = pixelMm(g, u, v);
          const bool roi = pointInPolygon(endoA, p) || pointInPolygon(endoB, p) ||
                           std::min(distanceToPolygon(endoA, p), distanceToPolygon(endoB, p)) < 4.0;
          const double excess = img.at(frame, u, v) - 550.0; // between myocardium (350) and blood (750)
          if (roi && excess > 0) {
            sum += excess * p;
            w += excess;
          }
        }
      return Eigen::Vector2d(sum / w);
    };
    const Eigen::Vector2d moveMm = centroid(moved.images.at(sl.name)) - centroid(plain.images.at(sl.name));
    const Eigen::Vector2d expected(shift.dot(g.rowDirection), shift.dot(g.columnDirection));
    EXPECT_LT((moveMm - expected).norm(), g.columnSpacing) << sl.name << ": pool moved " << moveMm.transpose()
                                                            << " mm, recorded " << expected.transpose();
    // The static body stays: pixels far from the heart are the same bytes (same noise seed).
    const Eigen::Vector2d lv = endoA.colwise().mean().transpose();
    int far = 0;
    for (int v = 0; v < g.rows; ++v)
      for (int u = 0; u < g.columns; ++u)
        if ((pixelMm(g, u, v) - lv).norm() > 90.0) {
          ++far;
          EXPECT_EQ(moved.images.at(sl.name).at(frame, u, v), plain.images.at(sl.name).at(frame, u, v));
        }
    EXPECT_GT(far, 0);
  }
  EXPECT_GT(longest, 1.0);
}

TEST(PhantomRealism, CoilBiasScalesTheUntaggedMyocardiumWithinOnePlusMinusFraction)
{
  PhantomOptions o = smallOptions(5);
  o.matrix = 96;
  o.pixelSize = 1.5;
  o.tags = false;
  o.snr = 500; // the ratio then shows the field, not the noise
  o.frames = 1;
  const Study plain = writeAndRead(o, "coil-plain");
  o.coilBias = 0.4;
  const Study biased = writeAndRead(o, "coil-biased");
  const SubjectHeart h = makeSubject(o);
  const ImagingPlan plan = planImaging(h, o);
  const Anatomy anatomy(h, o);
  const CoilField field = makeCoilField(plan, o.coilBias, o.seed);
  std::vector<double> blockMeans;
  double lo = 1e9, hi = -1e9;
  for (const PlannedSlice& ps : plan.slices) {
    const SliceGeometry& g = ps.geometry;
    // Untagged myocardium-signal tissue (LV and RV wall, chest-wall muscle) filling the whole
    // pixel and slab, in 4 x 4 blocks across the field of view.
    std::map<int, std::pair<double, int>> blocks;
    for (int v = 0; v < g.rows; ++v)
      for (int u = 0; u < g.columns; ++u) {
        bool uniform = true;
        for (double du : {-0.5, 0.0, 0.5})
          for (double dv : {-0.5, 0.0, 0.5})
            for (double dw : {-0.5, 0.0, 0.5}) {
              Eigen::Vector3d xED;
              const Tissue t = anatomy.classify(g.toPatient(u + du, v + dv) + dw * g.thickness * g.normal(), 0, xED);
              uniform = uniform && (t == Tissue::Myocardium || t == Tissue::RVWall || t == Tissue::Muscle);
            }
        if (!uniform)
          continue;
        const double ratio = double(biased.images.at(ps.name).at(0, u, v)) / plain.images.at(ps.name).at(0, u, v);
        EXPECT_NEAR(ratio, coilSensitivity(field, g.toPatient(u, v)), 0.01);
        lo = std::min(lo, ratio);
        hi = std::max(hi, ratio);
        auto& b = blocks[(4 * v / g.rows) * 4 + 4 * u / g.columns];
        b.first += ratio;
        ++b.second;
      }
    for (const auto& [id, b] : blocks)
      if (b.second >= 10)
        blockMeans.push_back(b.first / b.second);
  }
  ASSERT_GE(blockMeans.size(), 6u);
  const auto [mn, mx] = std::minmax_element(blockMeans.begin(), blockMeans.end());
  std::cout << "coil bias 0.4: myocardium-signal pixels " << lo << " to " << hi << ", block means " << *mn << " to "
            << *mx << " over " << blockMeans.size() << " blocks\n";
  EXPECT_GE(lo, 1 - o.coilBias - 0.01);
  EXPECT_LE(hi, 1 + o.coilBias + 0.01);
  EXPECT_GT(*mx - *mn, o.coilBias) << "the field spans less than half of 1 +/- F over the myocardium";
}

TEST(PhantomRealism, PapillaryMusclesDarkenTheCavityAndLeaveTheTruthAlone)
{
  PhantomOptions o = smallOptions(6);
  o.tags = false;
  o.snr = 200;
  o.saSlices = 3;
  o.sliceGap = 25; // 8, 33 and 58 mm below the base: base, mid and apical third
  o.matrix = 96;
  o.pixelSize = 1.5;
  const Study plain = writeAndRead(o, "papillary-plain");
  o.papillary = true;
  const Study pap = writeAndRead(o, "papillary-on");
  EXPECT_EQ(readAll(plain.dir / "truth/contours.csv"), readAll(pap.dir / "truth/contours.csv"));
  EXPECT_EQ(readAll(plain.dir / "truth/markers.csv"), readAll(pap.dir / "truth/markers.csv"));
  const auto endo = byKey(plain.contours);
  int darker = 0, brighter = 0;
  std::map<std::string, int> perSlice;
  for (const auto& sl : plain.manifest.slices) {
    if (sl.role != SliceRole::SA)
      continue;
    const SliceGeometry& g = plain.images.at(sl.name).geometry;
    for (int f = 0; f < o.frames; ++f) {
      const auto it = endo.find({sl.name, f, "endo"});
      if (it == endo.end())
        continue;
      const Eigen::MatrixX2d P = planeMm(it->second, g);
      for (int v = 0; v < g.rows; ++v)
        for (int u = 0; u < g.columns; ++u) {
          if (!pointInPolygon(P, pixelMm(g, u, v)))
            continue;
          const int d = int(pap.images.at(sl.name).at(f, u, v)) - int(plain.images.at(sl.name).at(f, u, v));
          if (d < -150) { // a third of the blood-myocardium contrast (750 - 350)
            ++darker;
            ++perSlice[sl.name];
          }
          brighter += d > 20;
        }
    }
  }
  std::cout << "papillary: " << darker << " cavity pixels darker (SA01 " << perSlice["SA01"] << ", SA02 "
            << perSlice["SA02"] << ", SA03 " << perSlice["SA03"] << ")\n";
  EXPECT_GT(darker, 30);
  EXPECT_GT(perSlice["SA02"] + perSlice["SA03"], perSlice["SA01"]) << "structures sit in the apical two thirds";
  EXPECT_EQ(brighter, 0);
}

TEST(PhantomRealism, EpicardialFatIsBrightJustOutsideTheTrueEpicardiumWhereItIsThick)
{
  PhantomOptions o = smallOptions(7);
  o.tags = false;
  o.snr = 100;
  o.saSlices = 3;
  o.sliceGap = 25;
  o.laSlices = 0;
  o.frames = 1;
  o.sliceThickness = 3; // little partial volume across the thin layer
  o.matrix = 96;
  o.pixelSize = 1.5;
  const Study plain = writeAndRead(o, "fat-plain");
  PhantomOptions of = o;
  of.epicardialFat = 6;
  const Study fat = writeAndRead(of, "fat-on");
  const SubjectHeart h = makeSubject(of);
  const Anatomy withFat(h, of), without(h, o);
  ASSERT_TRUE(withFat.epicardialFat().has_value());
  const auto epi = byKey(fat.contours);
  std::vector<double> thickFat, thickPlain, thinFat;
  for (const auto& sl : fat.manifest.slices) {
    const SliceImage& img = fat.images.at(sl.name);
    const SliceGeometry& g = img.geometry;
    const auto& pts = epi.at({sl.name, 0, "epi"});
    const Eigen::MatrixX2d P = planeMm(pts, g);
    const Eigen::Vector2d centre = P.colwise().mean().transpose();
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const Eigen::Vector2d p = P.row(k).transpose();
      const Eigen::Vector2d out = (p - centre).normalized();
      const Eigen::Vector2d q = p + 1.5 * out; // 1.5 mm outside the true epicardium
      const Eigen::Vector3d x = g.origin + q[0] * g.rowDirection + q[1] * g.columnDirection;
      const Eigen::Vector3d X = h.unvary(h.fromScanner(x));
      const double T = fatThickness(*withFat.epicardialFat(), h.shape, std::atan2(X.y(), X.x()), X.z());
      Eigen::Vector3d xED;
      const Tissue plainTissue = without.classify(x, 0, xED);
      if (plainTissue == Tissue::RVBlood || plainTissue == Tissue::RVWall)
        continue;
      const double a = bilinear(img, 0, q[0] / g.columnSpacing, q[1] / g.rowSpacing);
      if (T > 4.5) {
        thickFat.push_back(a);
        thickPlain.push_back(bilinear(plain.images.at(sl.name), 0, q[0] / g.columnSpacing, q[1] / g.rowSpacing));
      } else if (T < 1.0) {
        thinFat.push_back(a);
      }
    }
    // Never inside the RV, never inside the LV: fat only replaces static tissue.
    for (int v = 0; v < g.rows; ++v)
      for (int u = 0; u < g.columns; ++u) {
        Eigen::Vector3d xa, xb;
        const Tissue tf = withFat.classify(g.toPatient(u, v), 0, xa), tp = without.classify(g.toPatient(u, v), 0, xb);
        if (tf == Tissue::EpicardialFat)
          EXPECT_TRUE(tp == Tissue::Lung || tp == Tissue::Mediastinum || tp == Tissue::Muscle || tp == Tissue::Fat ||
                      tp == Tissue::Liver || tp == Tissue::Air)
              << "fat replaced tissue " << static_cast<int>(tp);
        else
          EXPECT_EQ(static_cast<int>(tf), static_cast<int>(tp));
      }
  }
  auto mean = [](const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); };
  ASSERT_GE(thickFat.size(), 10u);
  ASSERT_GE(thinFat.size(), 10u);
  std::cout << "epicardial fat 6 mm: 1.5 mm outside the epicardium " << mean(thickFat) << " where thick ("
            << thickFat.size() << " points; " << mean(thickPlain) << " without fat), " << mean(thinFat)
            << " where thin (" << thinFat.size() << ")\n";
  EXPECT_GT(mean(thickFat), 650.0); // fat 900
  EXPECT_LT(mean(thickPlain), 450.0);
  EXPECT_LT(mean(thinFat), mean(thickFat) - 150.0);
}

TEST(PhantomRealism, CineContrastHasBrightBloodDarkMyocardiumAndNoTags)
{
  PhantomOptions o = smallOptions(8);
  o.contrast = Contrast::Cine; // tags stays true: cine implies untagged
  o.snr = 50;
  o.matrix = 96;
  o.pixelSize = 1.5;
  const Study cine = writeAndRead(o, "cine");
  EXPECT_EQ(cine.manifest.generator.at("contrast"), "cine");
  EXPECT_EQ(cine.manifest.generator.at("tags"), "false");
  EXPECT_TRUE(cine.markers.empty());
  for (const auto& sl : cine.manifest.slices) {
    EXPECT_EQ(sl.tagSpacing, 0.0);
    EXPECT_TRUE(sl.tagAngles.empty());
  }
  PhantomOptions t = o;
  t.contrast = Contrast::Tagged;
  const Study tagged = writeAndRead(t, "cine-tagged-twin");
  const auto c = byKey(cine.contours);
  for (const auto& sl : cine.manifest.slices) {
    if (sl.role != SliceRole::SA)
      continue;
    const SliceGeometry& g = cine.images.at(sl.name).geometry;
    const Eigen::MatrixX2d endo = planeMm(c.at({sl.name, 0, "endo"}), g), epi = planeMm(c.at({sl.name, 0, "epi"}), g);
    std::vector<double> blood, myo, myoTagged;
    for (int v = 0; v < g.rows; ++v)
      for (int u = 0; u < g.columns; ++u) {
        const Eigen::Vector2d p = pixelMm(g, u, v);
        const double dEndo = distanceToPolygon(endo, p), dEpi = distanceToPolygon(epi, p);
        if (pointInPolygon(endo, p) && dEndo > 2.5)
          blood.push_back(cine.images.at(sl.name).at(0, u, v));
        else if (pointInPolygon(epi, p) && !pointInPolygon(endo, p) && dEndo > 2.5 && dEpi > 2.5) {
          myo.push_back(cine.images.at(sl.name).at(0, u, v));
          myoTagged.push_back(tagged.images.at(sl.name).at(0, u, v));
        }
      }
    ASSERT_GT(blood.size(), 20u);
    ASSERT_GT(myo.size(), 20u);
    auto stats = [](const std::vector<double>& x) {
      const double m = std::accumulate(x.begin(), x.end(), 0.0) / x.size();
      double s2 = 0;
      for (double a : x)
        s2 += (a - m) * (a - m);
      return std::make_pair(m, std::sqrt(s2 / x.size()) / m);
    };
    const auto [mb, cvb] = stats(blood);
    const auto [mm, cvm] = stats(myo);
    const auto [mt, cvt] = stats(myoTagged);
    std::cout << "cine " << sl.name << ": blood " << mb << ", myocardium " << mm << " (CV " << cvm
              << "; tagged twin CV " << cvt << ")\n";
    EXPECT_GT(mb, 2 * mm);
    EXPECT_LT(cvm, 0.08) << "tag modulation in cine myocardium";
    EXPECT_GT(cvt, 0.2);
  }
}

TEST(PhantomRealism, SmallHeartApicalCavityIsAbout15mmAndNearlyClosesAtEndSystole)
{
  for (std::uint64_t seed : {1u, 2u}) {
    PhantomOptions o; // the default 7-slice stack: SA07 is 68 mm below the base
    o.seed = seed;
    o.smallHeart = true;
    const SubjectHeart h = makeSubject(o);
    const ImagingPlan plan = planImaging(h, o);
    const double tes = h.endSystole * h.rrInterval;
    const PlannedSlice& apical = plan.slices[o.saSlices - 1];
    const SliceGeometry& g = apical.geometry;
    const TruthContour edEndo = truthContour(h, apical, 0, Wall::Endo), esEndo = truthContour(h, apical, tes, Wall::Endo);
    const TruthContour esEpi = truthContour(h, apical, tes, Wall::Epi);
    ASSERT_GE(edEndo.points.rows(), 3);
    ASSERT_GE(esEndo.points.rows(), 3) << "the apical cavity must still be there at ES";
    const double edArea = std::abs(polygonArea(planeMm(edEndo, g))), esArea = std::abs(polygonArea(planeMm(esEndo, g)));
    const double edDiameter = 2 * std::sqrt(edArea / M_PI);
    const double esWall = std::sqrt(std::abs(polygonArea(planeMm(esEpi, g))) / M_PI) - std::sqrt(esArea / M_PI);
    std::cout << "small heart seed " << seed << ", " << apical.name << ": ED cavity " << edDiameter
              << " mm across, ES area " << 100 * esArea / edArea << " % of ED (" << 2 * std::sqrt(esArea / M_PI)
              << " mm), ES wall " << esWall << " mm\n";
    EXPECT_GE(edDiameter, 10.0);
    EXPECT_LE(edDiameter, 20.0);
    EXPECT_LT(esArea, 0.25 * edArea);
    EXPECT_GT(esArea, 0.0);
    // The truth stays valid: every SA slice's true endocardium inside its epicardium, all cycle.
    for (const PlannedSlice& ps : plan.slices) {
      if (ps.role != SliceRole::SA)
        continue;
      for (int f = 0; f < o.frames; f += 3) {
        const double t = plan.triggerTimes[f];
        const TruthContour endo = truthContour(h, ps, t, Wall::Endo, 3.0), epi = truthContour(h, ps, t, Wall::Epi, 3.0);
        if (endo.points.rows() == 0)
          continue;
        const Eigen::MatrixX2d E = planeMm(epi, ps.geometry), N = planeMm(endo, ps.geometry);
        for (Eigen::Index k = 0; k < N.rows(); ++k)
          EXPECT_TRUE(pointInPolygon(E, N.row(k).transpose()) && distanceToPolygon(E, N.row(k).transpose()) > 1.0)
              << ps.name << " frame " << f << ": endocardium outside the epicardium";
      }
    }
  }
}

TEST(PhantomRealism, BloodTagsWashOutWithinNFramesAndBendWithTheFlow)
{
  PhantomOptions o = smallOptions(9); // frames of 40 ms
  o.frames = 20;
  o.matrix = 96;
  o.pixelSize = 1.5;
  o.saSlices = 1;
  o.laSlices = 1;
  auto measure = [](const PhantomOptions& opt, int frame, double& contrast, double& bend) {
    const SubjectHeart h = makeSubject(opt);
    const ImagingPlan plan = planImaging(h, opt);
    const Anatomy anatomy(h, opt);
    const PlannedSlice& la = plan.slices.back();
    const SliceGeometry& g = la.geometry;
    const double t = plan.triggerTimes[frame];
    const std::vector<double> s = renderSignal(anatomy, plan, la, t, true);
    const Eigen::MatrixX2d pool = planeMm(truthContour(h, la, t, Wall::Endo), g); // open curve, closed here
    auto inPool = [&](int u, int v) {
      const Eigen::Vector2d p = pixelMm(g, u, v);
      return pointInPolygon(pool, p) && distanceToPolygon(pool, p) > 3.0;
    };
    double lo = 1e9, hi = 0;
    for (int v = 0; v < g.rows; ++v)
      for (int u = 0; u < g.columns; ++u)
        if (inPool(u, v)) {
          lo = std::min(lo, s[v * g.columns + u]);
          hi = std::max(hi, s[v * g.columns + u]);
        }
    contrast = (hi - lo) / hi;
    // Bend: along each column the blood tag line's minimum against its straight ED row
    // (the LV map moves a row as a whole: z' depends on z only).
    const TagFamily& fam = la.tags.at(0);
    bend = 0;
    for (int line = -12; line <= 12; ++line) {
      std::vector<double> offsets;
      for (int u = 0; u < g.columns; ++u) {
        const double c0 = tagCoordinate(plan, fam, g.toPatient(u, 0)), c1 = tagCoordinate(plan, fam, g.toPatient(u, 1));
        const double v0 = (line - c0) / (c1 - c0);
        const int vi = static_cast<int>(std::lround(v0));
        if (vi < 3 || vi >= g.rows - 3 || !inPool(u, vi - 2) || !inPool(u, vi + 2))
          continue;
        int best = vi - 2;
        for (int v = vi - 2; v <= vi + 2; ++v)
          if (s[v * g.columns + u] < s[best * g.columns + u])
            best = v;
        if (best == vi - 2 || best == vi + 2)
          continue;
        const double a = s[(best - 1) * g.columns + u], b = s[best * g.columns + u], c = s[(best + 1) * g.columns + u];
        const double vmin = best + 0.5 * (a - c) / (a - 2 * b + c);
        offsets.push_back((vmin - v0) * g.rowSpacing);
      }
      if (offsets.size() >= 6) {
        const auto [mn, mx] = std::minmax_element(offsets.begin(), offsets.end());
        bend = std::max(bend, *mx - *mn);
      }
    }
  };
  double c1, b1, cN, bN, c1Plain, b1Plain, cNPlain, bNPlain;
  PhantomOptions w = o;
  w.bloodWashoutFrames = 3;
  measure(w, 1, c1, b1);
  measure(w, 3, cN, bN);
  measure(o, 1, c1Plain, b1Plain);
  measure(o, 3, cNPlain, bNPlain);
  std::cout << "blood tag contrast, wash-out 3 frames: frame 1 " << c1 << " (bend " << b1 << " mm), frame 3 " << cN
            << "; plain 60 ms: frame 1 " << c1Plain << " (bend " << b1Plain << " mm), frame 3 " << cNPlain << "\n";
  EXPECT_LT(cN, 0.05);
  EXPECT_GT(cNPlain, 0.05); // the plain phantom's 60 ms fade has not gone yet
  EXPECT_GT(c1, 0.2);
  EXPECT_GT(b1, 1.0) << "blood tags not bent by the flow";
  EXPECT_LT(b1Plain, 0.3);
}

TEST(PhantomRealism, BaseDescendsTheRequestedDistanceAtEndSystole)
{
  for (double mm : {10.0, 5.0}) {
    PhantomOptions o;
    o.saSlices = 1;
    o.laSlices = 0;
    o.frames = 20; // frame 7 is end-systole (0.35 RR)
    o.matrix = 32;
    o.pixelSize = 4;
    o.tags = false;
    o.baseDescent = mm;
    const Study s = writeAndRead(o, "descent");
    const SubjectHeart h = makeSubject(o);
    const ShellMesh shell = makeShellMesh(h.shape);
    auto baseCentre = [&](int f) {
      char name[32];
      std::snprintf(name, sizeof name, "truth/surface_f%02d.vtp", f);
      const TriangleMesh m = readTriangleMesh(s.dir / name);
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      int n = 0;
      for (Eigen::Index i = 0; i < m.V.rows(); ++i)
        if (shell.region[i] == static_cast<int>(SurfaceRegion::Base)) {
          sum += m.V.row(i).transpose();
          ++n;
        }
      return Eigen::Vector3d(sum / n);
    };
    const Eigen::Vector3d axis = jsonVector(s.subject.at("long_axis_apex_to_base"));
    const Eigen::Vector3d d = baseCentre(7) - baseCentre(0);
    std::cout << "base descent " << mm << " mm: base centre moved " << -d.dot(axis) << " mm towards the apex ("
              << d.norm() << " mm in all)\n";
    EXPECT_NEAR(-d.dot(axis), mm, 1.0);
    EXPECT_EQ(s.manifest.generator.at("base_descent_mm"), formatNumber(mm, 4));
  }
}

TEST(PhantomRealism, RealismHighStudyHasConsistentTruth)
{
  PhantomOptions o = smallOptions(10);
  o.saSlices = 3;
  o.sliceGap = 20;
  o.frames = 4;
  applyRealismHigh(o, {});
  EXPECT_EQ(o.misregistration, 5.0);
  EXPECT_EQ(o.contrast, Contrast::Tagged);
  const Study s = writeAndRead(o, "high");
  for (const char* key : {"misregistration_mm", "coil_bias", "papillary", "epicardial_fat_mm", "small_heart",
                          "blood_washout_frames", "base_descent_mm"})
    EXPECT_TRUE(s.manifest.generator.count(key)) << key;
  const SubjectHeart h = makeSubject(o);
  const ImagingPlan plan = planImaging(h, o);
  const auto contours = byKey(s.contours);
  std::map<std::string, const PlannedSlice*> planned;
  for (const auto& ps : plan.slices) {
    planned[ps.name] = &ps;
    const Eigen::Vector3d shift = jsonVector(s.subject.at("slice_shifts_mm").at(ps.name));
    EXPECT_LT((shift - ps.heartShift).norm(), 1e-5);
    EXPECT_LE(shift.norm(), 5.0 + 1e-6);
  }
  // Contours: SA endocardium inside the epicardium in every frame.
  for (const auto& [key, pts] : contours) {
    const auto& [slice, frame, label] = key;
    if (label != "endo" || planned.at(slice)->role != SliceRole::SA)
      continue;
    const SliceGeometry& g = planned.at(slice)->geometry;
    const Eigen::MatrixX2d E = planeMm(contours.at({slice, frame, "epi"}), g);
    for (const Eigen::Vector3d& p : pts) {
      const Eigen::Vector3d px = g.toPixel(p);
      EXPECT_TRUE(pointInPolygon(E, {px[0] * g.columnSpacing, px[1] * g.rowSpacing})) << slice << " " << frame;
    }
  }
  // Markers: in the (shifted) myocardium of their slice, on the tag planes of that breath-hold.
  ASSERT_GT(s.markers.size(), 50u);
  for (const auto& mk : s.markers) {
    const PlannedSlice& ps = *planned.at(mk.slice);
    const SliceGeometry& g = ps.geometry;
    const Eigen::Vector3d px = g.toPixel(mk.x);
    EXPECT_LT(std::abs(px[2]), 1e-3);
    const Eigen::Vector2d p(px[0] * g.columnSpacing, px[1] * g.rowSpacing);
    const Eigen::MatrixX2d epi = planeMm(contours.at({mk.slice, mk.frame, "epi"}), g);
    EXPECT_TRUE(pointInPolygon(epi, p) || distanceToPolygon(epi, p) < 0.02) << mk.id;
    const auto endo = contours.find({mk.slice, mk.frame, "endo"});
    if (endo != contours.end())
      EXPECT_FALSE(pointInPolygon(planeMm(endo->second, g), p)) << "marker " << mk.id << " in the cavity";
    Eigen::Vector3d X, xED;
    h.scannerToMaterial(mk.x - ps.heartShift, plan.triggerTimes[mk.frame], X, xED);
    EXPECT_NEAR(tagCoordinate(plan, ps.tags[0], xED + ps.heartShift), mk.i, 2e-4) << mk.id;
    EXPECT_NEAR(tagCoordinate(plan, ps.tags[1], xED + ps.heartShift), mk.j, 2e-4) << mk.id;
  }
  // Surfaces: closed, unshifted, incompressible.
  const double v0 = enclosedVolume(readTriangleMesh(s.dir / "truth/surface_f00.vtp"));
  for (int f = 0; f < o.frames; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "truth/surface_f%02d.vtp", f);
    const TriangleMesh m = readTriangleMesh(s.dir / name);
    EXPECT_TRUE(meshTopology(m).closedManifold()) << name;
    EXPECT_NEAR(enclosedVolume(m) / v0, 1.0, 0.01) << name;
  }
  const auto& cav = s.subject.at("cavity_volume_ml");
  EXPECT_LT(cav[1].get<double>(), cav[0].get<double>());
}

TEST(PhantomRealism, NonsenseRealismValuesAreRefusedNamingTheOption)
{
  const std::vector<std::pair<std::function<void(PhantomOptions&)>, std::string>> cases = {
      {[](PhantomOptions& o) { o.matrixRows = 5; }, "--matrix"},
      {[](PhantomOptions& o) { o.misregistration = -1; }, "--misregistration"},
      {[](PhantomOptions& o) { o.misregistration = std::nan(""); }, "--misregistration"},
      {[](PhantomOptions& o) { o.coilBias = 1.5; }, "--coil-bias"},
      {[](PhantomOptions& o) { o.epicardialFat = -2; }, "--epicardial-fat"},
      {[](PhantomOptions& o) { o.bloodWashoutFrames = -1; }, "--blood-washout-frames"},
      {[](PhantomOptions& o) { o.baseDescent = 40.0; }, "--base-descent"},
      {[](PhantomOptions& o) { o.baseDescent = -1.0; }, "--base-descent"}};
  for (const auto& [edit, option] : cases) {
    PhantomOptions o;
    edit(o);
    const std::string msg = test::errorOf([&] { o.validate(); });
    EXPECT_NE(msg.find(option), std::string::npos) << option << ": " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  EXPECT_NE(test::errorOf([] { parseContrast("sepia"); }).find("--contrast"), std::string::npos);
}

TEST(PhantomRealism, DefaultsAddNoKeysAndThePresetKeepsExplicitValues)
{
  const PhantomOptions plain;
  const auto m = plain.toMap();
  for (const char* key : {"matrix_rows", "misregistration_mm", "coil_bias", "papillary", "epicardial_fat_mm",
                          "contrast", "small_heart", "blood_washout_frames", "base_descent_mm"})
    EXPECT_EQ(m.count(key), 0u) << key;
  PhantomOptions o;
  o.misregistration = 2;
  o.papillary = false;
  applyRealismHigh(o, [](const std::string& flag) { return flag == "--misregistration" || flag == "--papillary"; });
  EXPECT_EQ(o.misregistration, 2.0);
  EXPECT_FALSE(o.papillary);
  EXPECT_EQ(o.coilBias, 0.4);
  EXPECT_EQ(o.epicardialFat, 6.0);
  EXPECT_TRUE(o.smallHeart);
  EXPECT_EQ(o.bloodWashoutFrames, 3);
  EXPECT_EQ(o.baseDescent.value_or(0), 10.0);
}
