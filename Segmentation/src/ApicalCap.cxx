#include "tagmesh/segmentation/ApicalCap.h"

#include "tagmesh/segmentation/Median.h"

#include <algorithm>
#include <cmath>

namespace tagmesh {
namespace {

double meanRadius(const Contour2D& c)
{
  const Eigen::Vector2d m = contourCentroid(c);
  double r = 0;
  for (const Eigen::Vector2d& p : c.points)
    r += (p - m).norm();
  return r / c.points.size();
}

// Rays whose level 1.5-3 px beyond the epicardium differs from the disk's by `step`.
double edgeFraction(const FloatImage& image, const ShortAxisBoundary& cap, double step)
{
  int edged = 0;
  for (const Eigen::Vector2d& p : cap.epi.points) {
    const Eigen::Vector2d d = (p - cap.centre).normalized();
    std::vector<double> beyond;
    for (double t = 1.5; t <= 3.0; t += 0.25)
      beyond.push_back(image.sample(p.x() + t * d.x(), p.y() + t * d.y()));
    edged += std::abs(median(beyond) - cap.wallLevel) >= step;
  }
  return double(edged) / cap.epi.points.size();
}

} // namespace

double capRadiusMm(double r1, double r2, double d12, double d23)
{
  if (!(r1 > r2) || !(d12 > 0))
    return 0.75 * r2;
  const double r = std::sqrt(std::max(0.0, r2 * r2 - (r1 * r1 - r2 * r2) * d23 / d12));
  return r < 0.45 * r2 ? 0.0 : r;
}

CapNeighbour capNeighbour(const ShortAxisBoundary& b, double pixelMm)
{
  return {b.epi.empty() ? 0.0 : meanRadius(b.epi) * pixelMm, b.wallLevel, 0.0};
}

std::optional<ShortAxisBoundary> apicalCap(const FloatImage& detagged, const Eigen::Vector2d& centre, double pixelMm,
                                           const CapNeighbour& neighbour, const ShortAxisBoundaryOptions& boundary,
                                           const ApicalCapOptions& o, ApicalCapMeasures* measures)
{
  const double outer = neighbour.epiRadiusMm / pixelMm, expected = neighbour.expectedRadiusMm;
  if (!(outer > 0) || !(expected > 0) || !detagged.inside(centre.x(), centre.y()))
    return std::nullopt;
  ShortAxisBoundaryOptions b = boundary;
  b.cavity = false;
  b.minWallMm = o.searchFrom * expected;
  b.maxWallMm = o.searchTo * expected;
  b.expectedWallMm = expected;
  b.thicknessWeight = o.radiusWeight;
  ShortAxisBoundary cap = shortAxisBoundary(detagged, centre, pixelMm, b);
  ApicalCapMeasures m;
  m.radiusRatio = meanRadius(cap.epi) / outer;
  m.levelRatio = cap.wallLevel / std::max(1e-9, neighbour.wallLevel);
  m.edgeFraction = edgeFraction(detagged, cap, o.edgeStep * cap.wallLevel);
  if (measures)
    *measures = m;
  const bool disk = m.radiusRatio * outer * pixelMm >= o.minRadiusMm && m.radiusRatio <= o.maxRadiusRatio &&
                    m.levelRatio >= o.minLevelRatio && m.levelRatio <= o.maxLevelRatio &&
                    m.edgeFraction >= o.minEdgeFraction;
  if (!disk)
    return std::nullopt;
  cap.apicalCap = true;
  return cap;
}

} // namespace tagmesh
