#include "tagmesh/landmarks/PieceSamples.h"

#include "tagmesh/landmarks/ContourGaps.h"
#include "tagmesh/landmarks/CorrespondingSamples.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace tagmesh {
namespace {

// A curve in sampling order; positions on it map back to the curve as given.
struct OrientedCurve {
  Eigen::MatrixX3d P;
  bool reversed = false;
  std::vector<double> cum;

  OrientedCurve(const Eigen::MatrixX3d& given, const LVFrame& f, const Eigen::Vector3d& n)
      : P(given), reversed(!startsOnReferenceSide(given, f, n))
  {
    if (reversed)
      P = given.colwise().reverse().eval();
    cum = cumulativeArcLength(P, false);
  }
  ArcPosition given(double arc) const
  {
    const ArcPosition q = arcPosition(cum, arc, false);
    if (!reversed)
      return q;
    return {static_cast<int>(P.rows()) - 2 - q.segment, 1 - q.t};
  }
};

// Each vertex's fraction of the curve's turn (see the header); none when the curve turns by
// less than 30 degrees round that point (a plane across the axis, a short basal arc).
std::optional<std::vector<double>> turnFractions(const Eigen::MatrixX3d& P, const LVFrame& f, const Eigen::Vector3d& n)
{
  Eigen::Vector3d down = -(f.axis - f.axis.dot(n) * n);
  if (!(f.length > 0) || down.norm() < 0.5)
    return std::nullopt;
  down.normalize();
  const Eigen::Vector3d u = acrossAxis(f, n), c = f.base - 0.5 * f.length * f.axis;
  std::vector<double> phi(static_cast<std::size_t>(P.rows()));
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const Eigen::Vector3d d = P.row(i).transpose() - c;
    phi[static_cast<std::size_t>(i)] = std::atan2(d.dot(u), d.dot(down));
  }
  const double first = phi.front(), span = first - phi.back();
  if (!(span > M_PI / 6))
    return std::nullopt;
  for (double& p : phi)
    p = (first - p) / span;
  return phi;
}

// Arc length along the curve where its turn fraction first reaches `target`, not before `from`.
double arcAtFraction(const OrientedCurve& m, const std::vector<double>& frac, double target, double from)
{
  for (std::size_t j = 0; j + 1 < frac.size(); ++j) {
    const double a = frac[j], b = frac[j + 1];
    if (m.cum[j + 1] < from || a == b || (a - target) * (b - target) > 0)
      continue;
    const double s = m.cum[j] + (target - a) / (b - a) * (m.cum[j + 1] - m.cum[j]);
    if (s >= from)
      return s;
  }
  return target > 0.5 ? m.cum.back() : from;
}

} // namespace

PairedSamples openPairedSamples(const Eigen::MatrixX3d& P, const LVFrame& imageFrame, const Eigen::Vector3d& imageNormal,
                                const Eigen::MatrixX3d& M, const LVFrame& modelFrame, const Eigen::Vector3d& modelNormal,
                                int count)
{
  auto whole = [&] {
    return PairedSamples{openContourSamples(P, imageFrame, imageNormal, count),
                         openContourSamples(M, modelFrame, modelNormal, count), std::vector<char>(count, 0)};
  };
  if (P.rows() < 3 || M.rows() < 2 || contourGaps(P, false).empty())
    return whole();
  const OrientedCurve image(P, imageFrame, imageNormal), model(M, modelFrame, modelNormal);
  const auto fi = turnFractions(image.P, imageFrame, imageNormal), fm = turnFractions(model.P, modelFrame, modelNormal);
  if (!fi || !fm)
    return whole();
  // Pieces of the image curve (first and last rows), in sampling order; single points left out.
  std::vector<std::pair<Eigen::Index, Eigen::Index>> pieces;
  Eigen::Index begin = 0;
  std::vector<Eigen::Index> ends = contourGaps(image.P, false);
  ends.push_back(image.P.rows() - 1);
  for (Eigen::Index e : ends) {
    if (e > begin)
      pieces.emplace_back(begin, e);
    begin = e + 1;
  }
  double drawn = 0;
  for (const auto& [b, e] : pieces)
    drawn += image.cum[e] - image.cum[b];
  if (pieces.size() < 2 || !(drawn > 0))
    return whole();

  PairedSamples out;
  double modelFrom = 0;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const auto [b, e] = pieces[k];
    const double m0 = k == 0 ? 0.0 : arcAtFraction(model, *fm, (*fi)[b], modelFrom);
    const double m1 = k + 1 == pieces.size() ? model.cum.back() : std::max(m0, arcAtFraction(model, *fm, (*fi)[e], m0));
    modelFrom = m1;
    const double i0 = image.cum[b], i1 = image.cum[e];
    const int n = std::max(2, static_cast<int>(std::lround(count * (i1 - i0) / drawn)));
    for (int j = 0; j < n; ++j) {
      const double s = static_cast<double>(j) / (n - 1);
      out.image.push_back(image.given(i0 + s * (i1 - i0)));
      out.model.push_back(model.given(m0 + s * (m1 - m0)));
      out.atGap.push_back((j == 0 && k > 0) || (j == n - 1 && k + 1 < pieces.size()));
    }
  }
  return out;
}

} // namespace tagmesh
