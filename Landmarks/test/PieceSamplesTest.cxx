// Long-axis curves drawn in pieces: samples stay on the drawn wall and pair with the model's
// curve at the same place, on a U whose model is the same U at another scale and position.
#include "tagmesh/landmarks/ContourGaps.h"
#include "tagmesh/landmarks/CorrespondingSamples.h"
#include "tagmesh/landmarks/PieceSamples.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tagmesh;

namespace {

// A half ellipse from base (z = 0) round the apex (z = -length) and back, in the x-z plane;
// rows whose parameter t (-90 to 90 degrees) lies in one of `gaps` are left out.
Eigen::MatrixX3d uCurve(int n, double width, double length, const Eigen::Vector3d& at,
                        const std::vector<std::pair<double, double>>& gaps = {})
{
  std::vector<Eigen::Vector3d> rows;
  for (int k = 0; k < n; ++k) {
    const double t = -M_PI / 2 + M_PI * k / (n - 1);
    bool skip = false;
    for (const auto& [a, b] : gaps)
      skip = skip || (t > a && t < b);
    if (!skip)
      rows.push_back(at + Eigen::Vector3d(width * std::sin(t), 0, -length * std::cos(t)));
  }
  Eigen::MatrixX3d P(static_cast<Eigen::Index>(rows.size()), 3);
  for (std::size_t i = 0; i < rows.size(); ++i)
    P.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
  return P;
}

LVFrame frameAt(const Eigen::Vector3d& base, double length)
{
  LVFrame f;
  f.base = base;
  f.length = length;
  f.lengthKnown = true;
  return f; // axis +z (apex to base), reference +x
}

// Distance from x to the half ellipse (dense sampling).
double toU(const Eigen::Vector3d& x, double width, double length, const Eigen::Vector3d& at)
{
  const Eigen::MatrixX3d U = uCurve(20001, width, length, at);
  return (U.rowwise() - x.transpose()).rowwise().norm().minCoeff();
}

} // namespace

TEST(PieceSamples, GapsAreStepsWiderThanFiveMedianSteps)
{
  const Eigen::MatrixX3d P = uCurve(100, 25, 80, Eigen::Vector3d::Zero(), {{-0.9, -0.6}, {0.2, 0.6}});
  const std::vector<Eigen::Index> g = contourGaps(P, false);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_GT((P.row(g[0] + 1) - P.row(g[0])).norm(), gapThreshold(P));
  EXPECT_EQ(contourGaps(uCurve(100, 25, 80, Eigen::Vector3d::Zero()), false).size(), 0u);
  // Closed: the open U's own opening is the closing step.
  EXPECT_EQ(contourGaps(uCurve(100, 25, 80, Eigen::Vector3d::Zero()), true).size(), 1u);
}

TEST(PieceSamples, CurveWithoutGapsIsSampledAsBefore)
{
  const Eigen::Vector3d n(0, 1, 0);
  const Eigen::MatrixX3d P = uCurve(300, 28, 85, Eigen::Vector3d(3, 1, 2));
  const Eigen::MatrixX3d M = uCurve(200, 22, 70, Eigen::Vector3d::Zero());
  const LVFrame fi = frameAt(Eigen::Vector3d(3, 1, 2), 85), fm = frameAt(Eigen::Vector3d::Zero(), 70);
  const PairedSamples q = openPairedSamples(P, fi, n, M, fm, n, 12);
  const auto qi = openContourSamples(P, fi, n, 12), qm = openContourSamples(M, fm, n, 12);
  ASSERT_EQ(q.image.size(), 12u);
  for (int k = 0; k < 12; ++k) {
    EXPECT_EQ(q.image[k].segment, qi[k].segment);
    EXPECT_DOUBLE_EQ(q.image[k].t, qi[k].t);
    EXPECT_EQ(q.model[k].segment, qm[k].segment);
    EXPECT_DOUBLE_EQ(q.model[k].t, qm[k].t);
  }
}

TEST(PieceSamples, PiecesPairWithTheSamePlaceOnTheModel)
{
  // The image is the model's U scaled by 1.25 and moved; the image has two gaps (38 mm and
  // 26 mm of wall, as an outflow tract and a valve leave), drawn in either direction.
  const double s = 1.25, w = 22, l = 70;
  const Eigen::Vector3d at(10, -4, 30), n(0, 1, 0);
  const LVFrame fi = frameAt(at, s * l), fm = frameAt(Eigen::Vector3d::Zero(), l);
  const Eigen::MatrixX3d M = uCurve(211, w, l, Eigen::Vector3d::Zero());
  for (bool reverse : {false, true}) {
    Eigen::MatrixX3d P = uCurve(400, s * w, s * l, at, {{-1.2, -0.75}, {0.9, 1.2}});
    if (reverse)
      P = P.colwise().reverse().eval();
    ASSERT_EQ(contourGaps(P, false).size(), 2u);
    const PairedSamples q = openPairedSamples(P, fi, n, M, fm, n, 12);
    ASSERT_GE(q.image.size(), 11u);
    ASSERT_EQ(q.image.size(), q.model.size());
    double worst = 0, onWall = 0;
    for (std::size_t k = 0; k < q.image.size(); ++k) {
      const Eigen::Vector3d x = pointAt(P, q.image[k]), m = pointAt(M, q.model[k]);
      worst = std::max(worst, (x - (at + s * m)).norm());
      onWall = std::max(onWall, toU(x, s * w, s * l, at));
    }
    EXPECT_LT(onWall, 0.05) << "an image sample lies on a gap's chord";
    EXPECT_LT(worst, 0.3) << "a sample pairs with another place of the model (mm, scaled)";
    // The first sample is the start on the reference side (+x), as openContourSamples orders.
    EXPECT_GT(pointAt(P, q.image.front()).x(), at.x());
  }
}
