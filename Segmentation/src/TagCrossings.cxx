#include "tagmesh/segmentation/TagCrossings.h"
#include "tagmesh/segmentation/Median.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>

namespace tagmesh {
namespace {

double wrap(double a) { return std::remainder(a, 2 * M_PI); } // to [-pi, pi]

bool insidePolygon(const Contour2D& c, const Eigen::Vector2d& p)
{
  bool in = false;
  const std::size_t n = c.points.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const auto& a = c.points[i];
    const auto& b = c.points[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

// The complex response at p from its four pixels, each brought to p along the family's
// nominal wave before the bilinear weights: at 3 px per tag period neighbours differ by 120
// degrees of phase, and interpolating the raw responses bends the phase between pixels (its
// slope swings from a third to three times the tags', so Newton on it stalls short of the
// crossing).
std::complex<double> demodulatedResponse(const TagFamilyResponse& r, const Eigen::Vector2d& p)
{
  const int columns = r.real.columns, rows = r.real.rows;
  const double u = std::clamp(p.x(), 0.0, columns - 1.0), v = std::clamp(p.y(), 0.0, rows - 1.0);
  const int u0 = std::min(static_cast<int>(u), std::max(0, columns - 2));
  const int v0 = std::min(static_cast<int>(v), std::max(0, rows - 2));
  double ku, kv;
  waveVector(r.nominal, ku, kv);
  std::complex<double> sum = 0;
  for (int dv = 0; dv <= 1; ++dv)
    for (int du = 0; du <= 1; ++du) {
      const int x = std::min(u0 + du, columns - 1), y = std::min(v0 + dv, rows - 1);
      const double w = (du ? u - u0 : 1 - (u - u0)) * (dv ? v - v0 : 1 - (v - v0));
      const double back = -2 * M_PI * (ku * (x - u) + kv * (y - v));
      sum += w * std::complex<double>(r.real.at(x, y), r.imag.at(x, y)) * std::polar(1.0, back);
    }
  return sum;
}

} // namespace

double responsePhase(const TagFamilyResponse& r, const Eigen::Vector2d& p) { return std::arg(demodulatedResponse(r, p)); }

double responseMagnitude(const TagFamilyResponse& r, const Eigen::Vector2d& p) { return std::abs(demodulatedResponse(r, p)); }

double tagLinesCrossed(const TagFamilyResponse& r, const Eigen::Vector2d& from, const Eigen::Vector2d& to)
{
  const double spacing = r.nominal.spacing;
  const int steps = std::max(1, static_cast<int>(std::ceil((to - from).norm() / (0.2 * spacing))));
  double total = 0, previous = responsePhase(r, from);
  for (int s = 1; s <= steps; ++s) {
    const double now = responsePhase(r, from + (to - from) * (static_cast<double>(s) / steps));
    total += wrap(now - previous);
    previous = now;
  }
  return total / (2 * M_PI);
}

bool refineTagCrossing(const TagFamilyResponse& a, const TagFamilyResponse& b, Eigen::Vector2d& p, int iterations)
{
  for (int it = 0; it < iterations; ++it) {
    if (!a.real.inside(p.x(), p.y()))
      return false;
    const int u = static_cast<int>(std::lround(p.x())), v = static_cast<int>(std::lround(p.y()));
    Eigen::Matrix2d J;
    J << a.waveU.at(u, v), a.waveV.at(u, v), b.waveU.at(u, v), b.waveV.at(u, v);
    J *= 2 * M_PI;
    const Eigen::Vector2d r(wrap(responsePhase(a, p) - M_PI), wrap(responsePhase(b, p) - M_PI));
    if (r.norm() < 0.01)
      return true;
    if (std::abs(J.determinant()) < 1e-9)
      return false;
    Eigen::Vector2d step = J.inverse() * r;
    if (step.norm() > 1.5)
      step *= 1.5 / step.norm();
    p -= step;
  }
  return a.real.inside(p.x(), p.y()) &&
         Eigen::Vector2d(wrap(responsePhase(a, p) - M_PI), wrap(responsePhase(b, p) - M_PI)).norm() < 0.01;
}

bool insideMyocardium(const Contour2D& endo, const Contour2D& epi, const Eigen::Vector2d& p)
{
  return !epi.empty() && insidePolygon(epi, p) && (endo.empty() || !insidePolygon(endo, p));
}

std::vector<Eigen::Vector2d> myocardialPixels(const Contour2D& endo, const Contour2D& epi, int columns, int rows)
{
  std::vector<Eigen::Vector2d> out;
  if (epi.empty())
    return out;
  double u0 = 1e300, v0 = 1e300, u1 = -1e300, v1 = -1e300;
  for (const auto& q : epi.points) {
    u0 = std::min(u0, q.x());
    v0 = std::min(v0, q.y());
    u1 = std::max(u1, q.x());
    v1 = std::max(v1, q.y());
  }
  for (int v = std::max(0, static_cast<int>(v0)); v <= std::min(rows - 1, static_cast<int>(v1) + 1); ++v)
    for (int u = std::max(0, static_cast<int>(u0)); u <= std::min(columns - 1, static_cast<int>(u1) + 1); ++u)
      if (insideMyocardium(endo, epi, Eigen::Vector2d(u, v)))
        out.emplace_back(u, v);
  return out;
}

std::pair<double, double> magnitudeFloors(const TagFamilyResponse& a, const TagFamilyResponse& b,
                                          const std::vector<Eigen::Vector2d>& wall, double fraction)
{
  std::vector<double> ma, mb;
  for (const Eigen::Vector2d& p : wall) {
    ma.push_back(a.magnitude.at(static_cast<int>(p.x()), static_cast<int>(p.y())));
    mb.push_back(b.magnitude.at(static_cast<int>(p.x()), static_cast<int>(p.y())));
  }
  return {fraction * median(ma), fraction * median(mb)};
}

std::vector<Eigen::Vector2d> detectTagCrossings(const TagFamilyResponse& a, const TagFamilyResponse& b,
                                                const Contour2D& endo, const Contour2D& epi,
                                                double minMagnitudeFraction)
{
  std::vector<Eigen::Vector2d> out;
  const double minSpacing = std::min(a.nominal.spacing, b.nominal.spacing);
  const std::vector<Eigen::Vector2d> seeds = myocardialPixels(endo, epi, a.real.columns, a.real.rows);
  const auto [minA, minB] = magnitudeFloors(a, b, seeds, minMagnitudeFraction);
  for (Eigen::Vector2d p : seeds) {
    if (!refineTagCrossing(a, b, p) || !insideMyocardium(endo, epi, p))
      continue;
    if (responseMagnitude(a, p) < minA || responseMagnitude(b, p) < minB)
      continue;
    const bool seen = std::any_of(out.begin(), out.end(), [&](const Eigen::Vector2d& q) {
      return (q - p).norm() < minSpacing / 3;
    });
    if (!seen)
      out.push_back(p);
  }
  return out;
}

std::vector<ContourTagPoint> contourTagCrossings(const TagFamilyResponse& family, const Contour2D& contour)
{
  std::vector<ContourTagPoint> out;
  const std::size_t n = contour.points.size();
  if (n < 2)
    return out;
  const std::size_t edges = contour.closed ? n : n - 1;
  for (std::size_t i = 0; i < edges; ++i) {
    const Eigen::Vector2d p = contour.points[i], q = contour.points[(i + 1) % n];
    // Sub-steps of at most half a pixel, so no tag line is stepped over.
    const int steps = std::max(1, static_cast<int>(std::ceil((q - p).norm() / 0.5)));
    double prev = wrap(responsePhase(family, p) - M_PI);
    for (int s = 1; s <= steps; ++s) {
      const double t = static_cast<double>(s) / steps;
      const Eigen::Vector2d x = p + t * (q - p);
      const double cur = wrap(responsePhase(family, x) - M_PI);
      // A sign change of the phase offset near zero (not the jump at +/- pi).
      if ((prev < 0) != (cur < 0) && std::abs(prev - cur) < M_PI) {
        const double f = prev / (prev - cur);
        const double tc = (s - 1 + f) / steps;
        out.push_back({p + tc * (q - p), i + tc});
      }
      prev = cur;
    }
  }
  return out;
}

} // namespace tagmesh
