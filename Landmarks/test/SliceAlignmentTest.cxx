// Breath-hold shifts recovered from the SA-LA crossings of an analytic LV (two nested half
// ellipsoids), contour smoothing against circles, and LA rows that start anywhere.
#include "tagmesh/landmarks/CentreLineAlignment.h"
#include "tagmesh/landmarks/ContourSmoothing.h"
#include "tagmesh/landmarks/SliceAlignment.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <random>

using namespace tagmesh;

namespace {

// Endocardium: radius 20 mm at the base (z = 0), apex 60 mm below; epicardium 28 / 68 mm.
struct Wall {
  double a, c;
};
const Wall kEndo{20, 60}, kEpi{28, 68};

Eigen::MatrixX3d saLoop(const Wall& w, double z, int n = 60)
{
  const double r = w.a * std::sqrt(1 - z * z / (w.c * w.c));
  Eigen::MatrixX3d P(n, 3);
  for (int k = 0; k < n; ++k)
    P.row(k) << r * std::cos(2 * M_PI * k / n), r * std::sin(2 * M_PI * k / n), z;
  return P;
}

// The long-axis cut at angle theta: from the base on one side round the apex to the other.
Eigen::MatrixX3d laCurve(const Wall& w, double theta, int n = 120)
{
  const Eigen::Vector3d d(std::cos(theta), std::sin(theta), 0);
  Eigen::MatrixX3d P(n, 3);
  for (int k = 0; k < n; ++k) {
    const double t = M_PI * k / (n - 1);
    P.row(k) = (w.a * std::cos(t) * d + Eigen::Vector3d(0, 0, -w.c * std::sin(t))).transpose();
  }
  return P;
}

std::vector<SliceContours> analyticLV(int laViews)
{
  std::vector<SliceContours> out;
  for (int k = 0; k < 5; ++k) {
    SliceContours s;
    s.slice = "SA" + std::to_string(k);
    s.role = SliceRole::SA;
    const double z = -8 - 9.0 * k;
    s.planePoint = Eigen::Vector3d(0, 0, z);
    s.normal = Eigen::Vector3d::UnitZ();
    s.endo = saLoop(kEndo, z);
    s.epi = saLoop(kEpi, z);
    out.push_back(s);
  }
  for (int k = 0; k < laViews; ++k) {
    SliceContours s;
    s.slice = "LA" + std::to_string(k);
    s.role = SliceRole::LA;
    const double theta = M_PI * k / laViews + 0.2;
    s.normal = Eigen::Vector3d(-std::sin(theta), std::cos(theta), 0);
    s.endo = laCurve(kEndo, theta);
    s.epi = laCurve(kEpi, theta);
    s.planePoint = s.epi.colwise().mean().transpose();
    out.push_back(s);
  }
  return out;
}

/// The in-plane shifts relative to the heart's mean position, as estimateSliceShifts gives them.
std::vector<Eigen::Vector3d> centred(const std::vector<SliceContours>& s, std::vector<Eigen::Vector3d> v)
{
  Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) {
    P += Eigen::Matrix3d::Identity() - s[i].normal * s[i].normal.transpose();
    sum += v[i];
  }
  const Eigen::Vector3d t = -P.completeOrthogonalDecomposition().pseudoInverse() * sum;
  for (std::size_t i = 0; i < s.size(); ++i)
    v[i] += t - t.dot(s[i].normal) * s[i].normal;
  return v;
}

} // namespace

TEST(SliceAlignment, ShiftsOfEverySliceComeBackFromTheCrossings)
{
  for (int views : {2, 3}) {
    const std::vector<SliceContours> truth = analyticLV(views);
    // Each slice moved in its plane by up to 4 mm in some direction.
    std::vector<Eigen::Vector3d> raw;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const Eigen::Vector3d n = truth[i].normal, a = n.unitOrthogonal(), b = n.cross(a);
      const double ang = 1.3 * static_cast<double>(i) + 0.4 * views, len = 1.0 + 0.6 * static_cast<double>(i % 5);
      raw.push_back(len * (std::cos(ang) * a + std::sin(ang) * b));
    }
    // Relative to the heart's mean position, as the estimate gives them (no slice can tell it).
    const std::vector<Eigen::Vector3d> applied = centred(truth, raw);
    SliceAlignment moved;
    for (std::size_t i = 0; i < truth.size(); ++i)
      moved.shifts.push_back({truth[i].slice, applied[i], 0});
    const std::vector<SliceContours> given = shiftSlices(truth, moved);
    const SliceAlignment est = estimateSliceShifts(given);
    EXPECT_GT(est.rmsBefore, 1.0);
    EXPECT_LT(est.rmsAfter, 0.05) << views << " views";
    ASSERT_EQ(est.shifts.size(), truth.size());
    for (std::size_t i = 0; i < truth.size(); ++i) {
      EXPECT_LT((est.shifts[i].shift + applied[i]).norm(), 0.1) << views << " views, " << truth[i].slice;
      EXPECT_LT(std::abs(est.shifts[i].shift.dot(truth[i].normal)), 1e-9); // in the slice's plane
      EXPECT_GT(est.shifts[i].crossings, 0);
    }
  }
}

TEST(SliceAlignment, AlignedSlicesStayAndWithoutLongAxisViewsNothingMoves)
{
  const SliceAlignment still = estimateSliceShifts(analyticLV(2));
  for (const SliceShift& s : still.shifts)
    EXPECT_LT(s.shift.norm(), 0.05) << s.slice;
  // One LA view sees each SA shift along one line only: nothing is corrected, and it says so.
  std::vector<SliceContours> oneView = analyticLV(1);
  oneView[2].endo = oneView[2].endo.rowwise() + Eigen::RowVector3d(2, 1, 0);
  oneView[2].epi = oneView[2].epi.rowwise() + Eigen::RowVector3d(2, 1, 0);
  const SliceAlignment one = estimateSliceShifts(oneView);
  EXPECT_GT(one.crossings, 0);
  EXPECT_NE(one.skipped.find("1 long-axis view"), std::string::npos) << one.skipped;
  for (const SliceShift& s : one.shifts)
    EXPECT_EQ(s.shift.norm(), 0.0);
  std::vector<SliceContours> saOnly = analyticLV(0);
  saOnly[1].endo = saOnly[1].endo.rowwise() + Eigen::RowVector3d(3, 0, 0);
  const SliceAlignment none = estimateSliceShifts(saOnly);
  EXPECT_EQ(none.crossings, 0);
  EXPECT_FALSE(none.skipped.empty());
  for (const SliceShift& s : none.shifts)
    EXPECT_EQ(s.shift.norm(), 0.0);
}

TEST(ContourSmoothing, NoiseFallsAndTheRadiusStays)
{
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.7);
  for (double radius : {8.0, 20.0, 30.0}) {
    const int n = static_cast<int>(2 * M_PI * radius / 2.8);
    Eigen::MatrixX3d clean(n, 3), noisy(n, 3);
    for (int k = 0; k < n; ++k) {
      const double t = 2 * M_PI * k / n;
      clean.row(k) << radius * std::cos(t), radius * std::sin(t), 4;
      const double dx = noise(rng), dy = noise(rng);
      noisy.row(k) = clean.row(k) + Eigen::RowVector3d(dx, dy, 0);
    }
    const Eigen::MatrixX3d s = smoothContour(noisy, true, 5.0);
    if (radius < 10) {
      // A loop too small for the width (an apical cavity) is left as drawn.
      EXPECT_EQ((s - noisy).cwiseAbs().maxCoeff(), 0.0);
      continue;
    }
    // A smooth contour stays where it is (a local mean would shrink it by 0.3-0.6 mm).
    EXPECT_LT((smoothContour(clean, true, 5.0) - clean).rowwise().norm().maxCoeff(), 0.03) << radius;
    auto radial = [&](const Eigen::MatrixX3d& P) { return P.leftCols<2>().rowwise().norm().array() - radius; };
    auto rms = [&](const Eigen::MatrixX3d& P) { return std::sqrt(radial(P).square().mean()); };
    EXPECT_LT(rms(s), 0.7 * rms(noisy)) << radius;
    EXPECT_NEAR(radial(s).mean(), radial(noisy).mean(), 0.1) << radius;
    EXPECT_LT((s.col(2).array() - 4).abs().maxCoeff(), 1e-9);
  }
}

TEST(ContourSmoothing, PiecesAreSmoothedApartAndKeepTheirEnds)
{
  // An LA curve with a 20 mm gap on one side: nothing is pulled across the gap.
  const Eigen::MatrixX3d full = laCurve(kEpi, 0.0);
  std::vector<int> keep;
  for (int k = 0; k < full.rows(); ++k)
    if (k < 10 || k > 22)
      keep.push_back(k);
  Eigen::MatrixX3d P(static_cast<Eigen::Index>(keep.size()), 3);
  for (std::size_t k = 0; k < keep.size(); ++k)
    P.row(static_cast<Eigen::Index>(k)) = full.row(keep[k]);
  const Eigen::MatrixX3d s = smoothContour(P, false, 5.0);
  EXPECT_LT((s - P).rowwise().norm().maxCoeff(), 0.1); // a gap pulled across would move them millimetres
}

TEST(SliceContours, LongAxisRowsThatStartAnywhereAreOpenedAtTheBase)
{
  const Eigen::MatrixX3d endo = laCurve(kEndo, 0.3), epi = laCurve(kEpi, 0.3);
  std::vector<ContourPoint> rows;
  auto add = [&](const std::string& slice, const std::string& label, const Eigen::MatrixX3d& P, int start) {
    for (Eigen::Index k = 0; k < P.rows(); ++k) {
      ContourPoint p;
      p.slice = slice;
      p.label = label;
      p.index = static_cast<int>(k);
      p.x = P.row((k + start) % P.rows()).transpose();
      rows.push_back(p);
    }
  };
  add("LA", "endo", endo, 37);
  add("LA", "epi", epi, 90);
  const std::map<std::string, SliceRole> roles{{"LA", SliceRole::LA}};
  const std::vector<SliceContours> s = groupSliceContours(rows, 0, roles);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_LT((s[0].endo - endo).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((s[0].epi - epi).cwiseAbs().maxCoeff(), 1e-12);
}

namespace {

void moveSlice(SliceContours& s, const Eigen::Vector3d& v)
{
  s.endo.rowwise() += v.transpose();
  s.epi.rowwise() += v.transpose();
  s.planePoint += v;
}

} // namespace

TEST(CentreLineAlignment, ATiltedStraightStackNeedsNoShiftAndShiftedSlicesComeBack)
{
  // The centres on a line tilted against the SA normal: nothing to correct.
  std::vector<SliceContours> stack = analyticLV(0);
  for (SliceContours& s : stack)
    moveSlice(s, Eigen::Vector3d(0.3 * s.planePoint.z(), -0.2 * s.planePoint.z(), 0));
  const SliceAlignment still = shiftsToCentreLine(stack);
  EXPECT_TRUE(still.skipped.empty());
  for (const SliceShift& sh : still.shifts)
    EXPECT_LT(sh.shift.norm(), 1e-9) << sh.slice;
  // Breath-hold shifts of 1.5-3 mm with no mean and no trend along the stack (what a line
  // through the centres cannot tell from a tilt) come back; one of 4 mm beside small ones
  // too, as the line's Huber weights let it go.
  const std::vector<Eigen::Vector3d> shifts = {{2, -1, 0}, {-1, 1.5, 0}, {-2, 0, 0}, {-1, -2, 0}, {2, 1.5, 0}};
  for (int trial = 0; trial < 2; ++trial) {
    std::vector<SliceContours> moved = stack;
    std::vector<Eigen::Vector3d> v = shifts;
    if (trial == 1)
      v = {{0.2, 0, 0}, {-0.1, 0.2, 0}, {4, 0, 0}, {-0.2, -0.1, 0}, {0.1, -0.1, 0}};
    for (std::size_t k = 0; k < v.size(); ++k)
      moveSlice(moved[k], v[k]);
    const SliceAlignment a = shiftsToCentreLine(moved);
    EXPECT_GT(a.rmsBefore, 0.5);
    EXPECT_LT(a.rmsAfter, 1e-9);
    for (std::size_t k = 0; k < v.size(); ++k) {
      // The shift found against the true one (measured 0.15-0.33 mm: the line absorbs a little).
      EXPECT_LT((a.shifts[k].shift + v[k]).norm(), 0.4) << trial << " " << a.shifts[k].slice;
    }
    if (trial == 1)
      EXPECT_LT((a.shifts[2].shift + v[2]).norm(), 0.3); // measured 0.25
  }
  // Fewer than 4 SA slices: nothing estimated, and why.
  const std::vector<SliceContours> three(stack.begin(), stack.begin() + 3);
  const SliceAlignment none = shiftsToCentreLine(three);
  EXPECT_NE(none.skipped.find("3 SA slices"), std::string::npos) << none.skipped;
}

TEST(SliceAlignment, ASliceNoCrossingSeesStaysWhereItIs)
{
  // A basal slice 5 mm above the LA curves' ends, and SA2 moved 2.2 mm: the crossings bring
  // SA2 back relative to the slices they see; the unseen slice is not moved (in the sum of
  // all shifts it used to take up the others' drift).
  std::vector<SliceContours> slices = analyticLV(2);
  SliceContours above = slices.front();
  above.slice = "SA-above";
  above.planePoint = Eigen::Vector3d(0, 0, 5);
  above.endo = saLoop(kEndo, 0).rowwise() + Eigen::RowVector3d(0, 0, 5);
  above.epi = saLoop(kEpi, 0).rowwise() + Eigen::RowVector3d(0, 0, 5);
  slices.push_back(above);
  slices[2].endo = slices[2].endo.rowwise() + Eigen::RowVector3d(2, 1, 0);
  slices[2].epi = slices[2].epi.rowwise() + Eigen::RowVector3d(2, 1, 0);
  const SliceAlignment est = estimateSliceShifts(slices);
  ASSERT_EQ(est.shifts.size(), slices.size());
  EXPECT_EQ(est.shifts.back().crossings, 0);
  EXPECT_LT(est.shifts.back().shift.norm(), 1e-3);
  EXPECT_LT((est.shifts[2].shift - est.shifts[0].shift + Eigen::Vector3d(2, 1, 0)).norm(), 0.1);
  EXPECT_LT(est.rmsAfter, 0.05);
}
