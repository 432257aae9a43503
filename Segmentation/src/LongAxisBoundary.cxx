#include "tagmesh/segmentation/LongAxisBoundary.h"

#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/Median.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace tagmesh {
namespace {

constexpr int kMinLongAxisRays = 8;

// Drops the points of each curve beyond the line through a and b (away from the apex) and
// ends the curve where it crosses that line.
void cutAtBaseLine(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& apexDirection,
                   ShortAxisBoundary& boundary)
{
  Eigen::Vector2d n(-(b - a).y(), (b - a).x()); // normal of the base line
  if (n.norm() < 1e-9)
    return;
  n.normalize();
  if (n.dot(apexDirection) > 0)
    n = -n; // towards the base side
  auto beyond = [&](const Eigen::Vector2d& p) { return (p - a).dot(n); };
  for (Contour2D* c : {&boundary.endo, &boundary.epi}) {
    auto& P = c->points;
    for (int end = 0; end < 2 && P.size() >= 3; ++end) {
      if (end == 1)
        std::reverse(P.begin(), P.end());
      std::size_t k = 0;
      while (k + 2 < P.size() && beyond(P[k + 1]) > 0)
        ++k;
      if (beyond(P[k]) > 0 && beyond(P[k + 1]) <= 0) {
        const double t = beyond(P[k]) / (beyond(P[k]) - beyond(P[k + 1]));
        P[k] = P[k] + t * (P[k + 1] - P[k]);
        P.erase(P.begin(), P.begin() + static_cast<std::ptrdiff_t>(k));
      }
      if (end == 1)
        std::reverse(P.begin(), P.end());
    }
  }
}

// Near the base the rays run almost along the wall and the endocardial edge fades into the
// atrium's blood, so the last `hookMm` of each endocardial end drift into the cavity: replace
// them by the straight continuation of the `fitMm` of wall before them.
void straightenEnds(Contour2D& c, double pixelMm, double hookMm, double fitMm)
{
  auto& P = c.points;
  for (int end = 0; end < 2 && P.size() >= 8 && hookMm > 0; ++end) {
    if (end == 1)
      std::reverse(P.begin(), P.end());
    std::vector<double> arc(P.size(), 0.0);
    for (std::size_t i = 1; i < P.size(); ++i)
      arc[i] = arc[i - 1] + (P[i] - P[i - 1]).norm() * pixelMm;
    std::size_t a = 0;
    while (a < P.size() && arc[a] < hookMm)
      ++a;
    std::size_t b = a;
    while (b < P.size() && arc[b] < hookMm + fitMm)
      ++b;
    if (b < P.size() && b - a >= 2) {
      Eigen::Vector2d m = Eigen::Vector2d::Zero();
      for (std::size_t i = a; i < b; ++i)
        m += P[i] / static_cast<double>(b - a);
      Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
      for (std::size_t i = a; i < b; ++i)
        cov += (P[i] - m) * (P[i] - m).transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
      Eigen::Vector2d d = eig.eigenvectors().col(1);
      if (d.dot(P[a] - P[b - 1]) < 0)
        d = -d; // towards the end
      const double at = (P[a] - m).dot(d);
      for (std::size_t i = 0; i < a; ++i) // beyond the old end, so the base cut can shorten it
        P[i] = m + (at + 2.0 * (arc[a] - arc[i]) / pixelMm) * d;
    }
    if (end == 1)
      std::reverse(P.begin(), P.end());
  }
}

} // namespace

ShortAxisBoundary longAxisBoundary(const FloatImage& detagged, const Eigen::Vector2d& centre,
                                   const Eigen::Vector2d& apexDirection, double pixelMm,
                                   const LongAxisBoundaryOptions& o, const ShortAxisBoundary* previous)
{
  if (!(apexDirection.norm() > 0))
    throw Error("long-axis boundary: no apex direction");
  ShortAxisBoundaryOptions ro = o.rays;
  const double apexAngle = std::atan2(apexDirection.y(), apexDirection.x()) * 180.0 / M_PI;
  ro.startAngleDeg = apexAngle - o.halfSpanDeg;
  ro.spanDeg = 2 * o.halfSpanDeg;
  ShortAxisBoundary b = shortAxisBoundary(detagged, centre, pixelMm, ro, previous);
  const int K = static_cast<int>(b.epi.points.size());
  if (K < kMinLongAxisRays || b.endo.empty())
    return b;
  // Wall/blood ratio per ray; its typical value from the apical half of the rays.
  std::vector<double> ratio(K);
  for (int k = 0; k < K; ++k)
    ratio[k] = b.rayWallLevels[k] / std::max(1e-9, b.bloodLevel);
  std::vector<double> mid(ratio.begin() + K / 4, ratio.begin() + 3 * K / 4);
  std::nth_element(mid.begin(), mid.begin() + mid.size() / 2, mid.end());
  const double cut = o.minWallRatio * mid[mid.size() / 2];
  // Walk from the apical window's edges to each end; the wall ends at the first two rays in a
  // row below the cut, on the darkest ray of that dip (at most two rays on): the rays before
  // it still cross wall, obliquely, with the dark beyond the base's corner; those past it, the
  // atrium. The apex itself is never a base: at end-systole its wall can be thin and darkened
  // by the lung beyond it.
  const int window = std::clamp(static_cast<int>(o.apexWindowDeg / (2 * o.halfSpanDeg) * (K - 1)), 0, K / 2 - 1);
  int lo = 0, hi = K - 1;
  for (int k = K / 2 - window; k > 0; --k)
    if (ratio[k] < cut && ratio[k - 1] < cut) {
      lo = k - 1;
      while (lo > std::max(0, k - 3) && ratio[lo - 1] < ratio[lo])
        --lo;
      break;
    }
  for (int k = K / 2 + window; k + 1 < K; ++k)
    if (ratio[k] < cut && ratio[k + 1] < cut) {
      hi = k + 1;
      while (hi < std::min(K - 1, k + 3) && ratio[hi + 1] < ratio[hi])
        ++hi;
      break;
    }
  // A faint epicardium (cine: the wall against mediastinum or liver) loses to the tail of the
  // bright cavity's edge at the least wall thickness, 7 px inside the truth: search again
  // towards the SA slices' wall. The extent stays the first search's: the wall levels of the
  // second, brighter where its curve takes in neighbours, cut 16 px of good wall as base.
  if (o.expectedWallMm > 0 && hi > lo) {
    std::vector<double> thickness;
    for (int k = lo; k <= hi; ++k)
      thickness.push_back((b.epi.points[k] - b.endo.points[k]).norm() * pixelMm);
    if (median(thickness) < o.thinWallRatio * o.expectedWallMm) {
      ro.expectedWallMm = o.expectedWallMm;
      ShortAxisBoundary again = shortAxisBoundary(detagged, centre, pixelMm, ro, previous); // the same rays
      b.epi = std::move(again.epi);
      b.rayWallLevels = std::move(again.rayWallLevels);
      b.wallLevel = again.wallLevel;
    }
  }
  // Too few rays between the cuts (little of the slice looks like wall): no curves, so
  // the caller leaves this frame out instead of shipping a guess.
  if (hi - lo + 1 < kMinLongAxisRays) {
    b.endo.points.clear();
    b.epi.points.clear();
    b.rayWallLevels.clear();
    return b;
  }
  auto trim = [&](Contour2D& c) {
    c.points = std::vector<Eigen::Vector2d>(c.points.begin() + lo, c.points.begin() + hi + 1);
    c.closed = false;
  };
  trim(b.endo);
  trim(b.epi);
  b.rayWallLevels = std::vector<double>(b.rayWallLevels.begin() + lo, b.rayWallLevels.begin() + hi + 1);
  // Rays leave the wall obliquely near the base, so the epicardium's last ray ends beyond the
  // base: cut both curves at the base line through the endocardium's ends (the annulus).
  if (b.endo.points.size() >= 2) {
    // The base line from the endocardial ends as found; then the ends straightened and cut.
    const Eigen::Vector2d e0 = b.endo.points.front(), e1 = b.endo.points.back();
    straightenEnds(b.endo, pixelMm, o.endoHookMm, 8.0);
    cutAtBaseLine(e0, e1, apexDirection, b);
  }
  return b;
}

std::optional<Eigen::Vector2d> poolEndAlong(const FloatImage& detagged, const Eigen::Vector2d& start,
                                            const Eigen::Vector2d& direction, double pixelMm, double level,
                                            double maxMm)
{
  const Eigen::Vector2d across(-direction.y(), direction.x());
  std::vector<double> core;
  for (double dy = -2; dy <= 2; dy += 1)
    for (double dx = -2; dx <= 2; dx += 1)
      if (detagged.inside(start.x() + dx, start.y() + dy))
        core.push_back(detagged.sample(start.x() + dx, start.y() + dy));
  const double cut = level * median(core);
  int below = 0;
  for (double s = 0.5; s * pixelMm <= maxMm; s += 0.5) {
    double sum = 0;
    int n = 0;
    for (int k = -2; k <= 2; ++k) {
      const Eigen::Vector2d p = start + s * direction + k * across;
      if (detagged.inside(p.x(), p.y())) {
        sum += detagged.sample(p.x(), p.y());
        ++n;
      }
    }
    if (n == 0)
      return std::nullopt; // off the image
    below = sum / n < cut ? below + 1 : 0;
    if (below == 3)
      return start + (s - 1.0) * direction;
  }
  return std::nullopt;
}

} // namespace tagmesh
