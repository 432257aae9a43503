#include "tagmesh/phantom/TruthContours.h"

#include "tagmesh/landmarks/ContourSampling.h"

#include <cmath>
#include <optional>
#include <vector>

namespace tagmesh::phantom {
namespace {

struct WallProbe {
  const SubjectHeart& h;
  double c;
  Wall wall;
  /// (wall level, base level) at scanner point x: inside the wall's solid when both < 0.
  std::pair<double, double> levels(const Eigen::Vector3d& x) const
  {
    const Eigen::Vector3d X = h.unvary(h.unmove(h.fromScanner(x), c));
    const double r = std::hypot(X.x(), X.y());
    const Spheroid& s = wall == Wall::Endo ? h.shape.endo : h.shape.epi;
    return {s.level(r, X.z()), X.z() - h.shape.baseZ};
  }
  bool inside(const Eigen::Vector3d& x) const
  {
    const auto [f, b] = levels(x);
    return f < 0 && b < 0;
  }
};

/// Distance along the ray to the wall, or nothing when the ray leaves through the base first.
std::optional<double> castRay(const WallProbe& probe, const Eigen::Vector3d& c, const Eigen::Vector3d& d)
{
  constexpr double kStep = 0.25, kMax = 150.0;
  double s0 = 0;
  for (double s = kStep; s <= kMax; s += kStep) {
    const auto [f, b] = probe.levels(c + s * d);
    if (b >= 0 && f < 0)
      return std::nullopt; // left through the base plane
    if (f >= 0) {
      double lo = s0, hi = s;
      for (int it = 0; it < 50; ++it) {
        const double mid = 0.5 * (lo + hi);
        (probe.levels(c + mid * d).first < 0 ? lo : hi) = mid;
      }
      const double hit = 0.5 * (lo + hi);
      if (probe.levels(c + hit * d).second >= 0)
        return std::nullopt;
      return hit;
    }
    s0 = s;
  }
  return std::nullopt;
}

} // namespace

TruthContour truthContour(const SubjectHeart& h, const PlannedSlice& slice, double t, Wall wall, double spacing)
{
  TruthContour out;
  const SliceGeometry& g = slice.geometry;
  const Eigen::Vector3d n = g.normal();
  const double c = h.contraction(t);
  const WallProbe probe{h, c, wall};
  // Start inside the cavity: on the LV axis (invariant under the motion), in this plane.
  const Eigen::Vector3d a0 = h.toScanner(Eigen::Vector3d::Zero());
  const Eigen::Vector3d ax = h.longAxis();
  Eigen::Vector3d centre;
  if (std::abs(ax.dot(n)) > 0.5) {
    centre = a0 + ax * (n.dot(g.origin - a0) / n.dot(ax));
  } else {
    // The plane holds the axis: pick the axis point at the cavity's middle height now.
    const double za = h.apexZ();
    const double lambda = 1 - h.longitudinalShortening * c;
    const double zMid = za + (h.shape.endo.zc * h.axialStretch - za) * lambda;
    centre = h.toScanner(Eigen::Vector3d(0, 0, zMid));
    centre -= n * n.dot(centre - g.origin);
  }
  if (!probe.inside(centre))
    return out;
  constexpr int kRays = 720;
  std::vector<std::optional<double>> hits(kRays);
  auto dir = [&](double th) { return Eigen::Vector3d(std::cos(th) * g.rowDirection + std::sin(th) * g.columnDirection); };
  for (int k = 0; k < kRays; ++k)
    hits[k] = castRay(probe, centre, dir(2 * M_PI * k / kRays));
  int firstMissEnd = -1; // index of the first hit after a miss
  for (int k = 0; k < kRays; ++k)
    if (hits[k] && !hits[(k + kRays - 1) % kRays])
      firstMissEnd = k;
  std::vector<Eigen::Vector3d> pts;
  if (firstMissEnd < 0) {
    if (!hits[0])
      return out; // no ray reaches the wall
    for (int k = 0; k < kRays; ++k)
      pts.push_back(centre + *hits[k] * dir(2 * M_PI * k / kRays));
    out.closed = true;
  } else {
    // Open curve: refine both ends (where the wall meets the base plane) by bisection on angle.
    auto refine = [&](double thMiss, double thHit) {
      for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (thMiss + thHit);
        (castRay(probe, centre, dir(mid)) ? thHit : thMiss) = mid;
      }
      const auto s = castRay(probe, centre, dir(thHit));
      return Eigen::Vector3d(centre + *s * dir(thHit));
    };
    const double dth = 2 * M_PI / kRays;
    pts.push_back(refine((firstMissEnd - 1) * dth, firstMissEnd * dth));
    int k = firstMissEnd;
    int count = 0;
    while (hits[k % kRays] && count < kRays) {
      pts.push_back(centre + *hits[k % kRays] * dir((k % kRays) * dth));
      ++k;
      ++count;
    }
    pts.push_back(refine(k * dth, (k - 1) * dth));
    out.closed = false;
  }
  Eigen::MatrixXd P(pts.size(), 3);
  for (std::size_t i = 0; i < pts.size(); ++i)
    P.row(i) = pts[i].transpose();
  const int count = sampleCountForSpacing(P, spacing, out.closed);
  out.points = resampleByArcLength(P, count, out.closed);
  if (!slice.heartShift.isZero())
    out.points.rowwise() += slice.heartShift.transpose();
  return out;
}

} // namespace tagmesh::phantom
