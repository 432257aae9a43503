#include "tagmesh/segmentation/ApicalCap.h"

#include <algorithm>
#include <cmath>

namespace tagmesh {
namespace {

double meanRadius(const Contour2D& c, const Eigen::Vector2d& centre)
{
  double sum = 0;
  for (const Eigen::Vector2d& p : c.points)
    sum += (p - centre).norm();
  return c.points.empty() ? 0.0 : sum / c.points.size();
}

} // namespace

std::optional<ShortAxisBoundary> apicalCapBoundary(const FloatImage& detagged, const Eigen::Vector2d& axisPoint,
                                                   double pixelMm, const ShortAxisBoundary& neighbour,
                                                   double expectedRadiusMm, const ShortAxisBoundaryOptions& options)
{
  if (neighbour.epi.empty() || neighbour.endo.empty() || !detagged.inside(axisPoint.x(), axisPoint.y()))
    return std::nullopt;
  const double limit = meanRadius(neighbour.epi, contourCentroid(neighbour.epi));
  ShortAxisBoundaryOptions o = options;
  o.maxWallMm = 1.25 * limit * pixelMm; // the disc's radius: the search from its centre
  o.maxRadiusMm = std::max(o.maxRadiusMm, o.maxWallMm + 5);
  o.expectedWallMm = expectedRadiusMm;
  ShortAxisBoundary noPool; // a previous frame without a cavity: no endocardial search
  ShortAxisBoundary cap = shortAxisBoundary(detagged, axisPoint, pixelMm, o, &noPool);
  // The disc need not sit on the axis point exactly (the axis is fitted through a few
  // centroids): search again from its own centre.
  const Eigen::Vector2d c = contourCentroid(cap.epi);
  if (detagged.inside(c.x(), c.y()))
    cap = shortAxisBoundary(detagged, c, pixelMm, o, &noPool);
  const double r = meanRadius(cap.epi, cap.centre);
  const double wallRatio = cap.wallLevel / std::max(1e-9, neighbour.wallLevel);
  const double edge = std::abs(cap.wallLevel - cap.outsideLevel) / std::max(1e-9, cap.wallLevel);
  const double pool = neighbour.wallLevel + 0.6 * (neighbour.bloodLevel - neighbour.wallLevel);
  if (cap.bloodLevel >= pool || r > limit || r * pixelMm < 3.0 || wallRatio > 1.6 ||
      wallRatio < 1 / 1.6 || edge < 0.1)
    return std::nullopt;
  cap.endo = Contour2D{};
  cap.endo.closed = true;
  return cap;
}

double expectedCapRadius(double r1, double r2, double d12, double d2)
{
  if (!(r1 > 0) || !(d12 > 0))
    return 0.6 * r2;
  return std::clamp(r2 + (r2 - r1) * d2 / d12, 0.35 * r2, 0.9 * r2);
}

} // namespace tagmesh
