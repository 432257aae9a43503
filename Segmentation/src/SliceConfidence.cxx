#include "tagmesh/segmentation/SliceConfidence.h"

#include "tagmesh/segmentation/Median.h"

#include <algorithm>
#include <cmath>

namespace tagmesh {
namespace {

double perimeter(const Contour2D& c)
{
  double p = 0;
  for (std::size_t k = 0; k < c.points.size(); ++k)
    p += (c.points[(k + 1) % c.points.size()] - c.points[k]).norm();
  return p;
}

// 4 pi A / P^2: 1 for a disc, lower for a crescent (the LV and RV pools merged) or a ragged edge.
double roundness(const Contour2D& c)
{
  const double p = perimeter(c);
  return p > 0 ? 4 * M_PI * contourArea(c) / (p * p) : 0;
}

// Wall thickness along the shared rays (pixels), empty when the contours do not share them.
std::vector<double> rayThickness(const ShortAxisBoundary& b)
{
  std::vector<double> t;
  if (b.endo.points.size() == b.epi.points.size())
    for (std::size_t k = 0; k < b.endo.points.size(); ++k)
      t.push_back((b.epi.points[k] - b.endo.points[k]).norm());
  return t;
}

// An apical cap has no blood to contrast with: its disk was judged against its neighbour's
// wall and on its edge when it was found (ApicalCap.h).
double contrastTerm(const ShortAxisBoundary& b)
{
  if (b.apicalCap)
    return 1;
  return confidenceRamp((b.bloodLevel - b.wallLevel) / std::max(1e-9, b.bloodLevel), 0.1, 0.3);
}

// Round endocardium (a closing apical cavity has none: the epicardium then) and a wall whose
// thickness varies little around the slice (coefficient of variation).
double shapeTerm(const ShortAxisBoundary& b)
{
  const double round = confidenceRamp(roundness(b.endo.empty() ? b.epi : b.endo), 0.5, 0.8);
  const std::vector<double> t = rayThickness(b);
  if (t.size() < 3)
    return round;
  double mean = 0, var = 0;
  for (double x : t)
    mean += x;
  mean /= t.size();
  for (double x : t)
    var += (x - mean) * (x - mean);
  const double cv = std::sqrt(var / t.size()) / std::max(1e-9, mean);
  return std::min(round, confidenceRamp(cv, 0.6, 0.3));
}

double areaMm2(const Contour2D& c, const SliceGeometry& g) { return contourArea(c) * g.columnSpacing * g.rowSpacing; }

// 90th percentile of the epicardial area's frame-to-frame change (log ratio) over kept pairs.
double temporalTerm(const SliceContoursOverCycle& s)
{
  const std::size_t n = s.frames.size();
  std::vector<double> jumps;
  for (std::size_t f = 0; f < n && n > 1; ++f) {
    const std::size_t g = (f + n - 1) % n;
    if (!s.kept[f] || !s.kept[g] || s.frames[f].epi.empty() || s.frames[g].epi.empty())
      continue;
    jumps.push_back(std::abs(std::log(std::max(1e-9, contourArea(s.frames[f].epi)) /
                                      std::max(1e-9, contourArea(s.frames[g].epi)))));
  }
  if (jumps.empty())
    return 1;
  std::sort(jumps.begin(), jumps.end());
  return confidenceRamp(jumps[std::min(jumps.size() - 1, static_cast<std::size_t>(0.9 * jumps.size()))], 0.35, 0.12);
}

double distanceToLine(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& p)
{
  const Eigen::Vector3d d = (b - a).normalized(), q = p - a;
  return (q - d * d.dot(q)).norm();
}

// Distance (mm) of p from the line the `others` agree on: of the lines through two of them,
// the one with the smallest median distance to all of them (one stray slice cannot tilt it).
double lineDistance(const std::vector<Eigen::Vector3d>& others, const Eigen::Vector3d& p)
{
  double best = INFINITY, distance = INFINITY;
  for (std::size_t a = 0; a < others.size(); ++a)
    for (std::size_t b = a + 1; b < others.size(); ++b) {
      if ((others[b] - others[a]).norm() < 1e-6)
        continue;
      std::vector<double> d;
      for (const auto& q : others)
        d.push_back(distanceToLine(others[a], others[b], q));
      const double spread = median(d);
      if (spread < best) {
        best = spread;
        distance = distanceToLine(others[a], others[b], p);
      }
    }
  return distance;
}

} // namespace

double SliceConfidence::value() const { return std::min({contrast, shape, centreLine, neighbours, temporal}); }

const char* SliceConfidence::weakest() const
{
  const double v = value();
  if (v == contrast)
    return "contrast";
  if (v == shape)
    return "shape";
  if (v == centreLine)
    return "centre line";
  if (v == neighbours)
    return "neighbours";
  return "temporal";
}

double confidenceRamp(double x, double zeroAt, double oneAt)
{
  if (!std::isfinite(x))
    return 0;
  return std::clamp((x - zeroAt) / (oneAt - zeroAt), 0.0, 1.0);
}

std::vector<SliceConfidence> shortAxisConfidence(const std::vector<SliceContoursOverCycle>& slices, int ed)
{
  std::vector<SliceConfidence> out(slices.size());
  // Per-frame terms: their median over the kept frames.
  for (std::size_t i = 0; i < slices.size(); ++i) {
    std::vector<double> contrast, shape;
    for (std::size_t f = 0; f < slices[i].frames.size(); ++f)
      if (slices[i].kept[f] && !slices[i].frames[f].epi.empty()) {
        contrast.push_back(contrastTerm(slices[i].frames[f]));
        shape.push_back(shapeTerm(slices[i].frames[f]));
      }
    if (contrast.empty()) {
      out[i] = {0, 0, 0, 0, 0};
      continue;
    }
    out[i].contrast = median(contrast);
    out[i].shape = median(shape);
    out[i].temporal = temporalTerm(slices[i]);
  }
  // Against the other slices at end-diastole.
  std::vector<std::size_t> at;
  std::vector<Eigen::Vector3d> centre;
  std::vector<double> wallMm, epiArea, cavityArea; // cavity 0: none (apex)
  for (std::size_t i = 0; i < slices.size(); ++i) {
    const SliceContoursOverCycle& s = slices[i];
    if (ed >= static_cast<int>(s.frames.size()) || !s.kept[ed] || s.frames[ed].epi.empty())
      continue;
    const ShortAxisBoundary& b = s.frames[ed];
    const Eigen::Vector2d c = contourCentroid(b.endo.empty() ? b.epi : b.endo);
    at.push_back(i);
    centre.push_back(s.geometry.toPatient(c.x(), c.y()));
    wallMm.push_back(median(rayThickness(b)) * s.geometry.pixelMm());
    epiArea.push_back(areaMm2(b.epi, s.geometry));
    cavityArea.push_back(b.endo.empty() ? 0.0 : areaMm2(b.endo, s.geometry));
  }
  if (at.size() < 3)
    return out;
  for (std::size_t k = 0; k < at.size(); ++k) {
    std::vector<Eigen::Vector3d> others;
    std::vector<double> otherWalls;
    std::vector<std::pair<double, double>> byDistance; // (distance, |log epicardial area ratio|)
    std::vector<std::pair<double, double>> cavities;   // (distance, log cavity area ratio)
    for (std::size_t m = 0; m < at.size(); ++m)
      if (m != k) {
        const double d = (centre[m] - centre[k]).norm();
        others.push_back(centre[m]);
        if (!slices[at[m]].frames[ed].apicalCap)
          otherWalls.push_back(wallMm[m]);
        byDistance.emplace_back(d, std::abs(std::log(std::max(1e-9, epiArea[k]) / std::max(1e-9, epiArea[m]))));
        if (cavityArea[k] > 0 && cavityArea[m] > 0)
          cavities.emplace_back(d, std::log(cavityArea[k] / cavityArea[m]));
      }
    std::sort(byDistance.begin(), byDistance.end());
    std::sort(cavities.begin(), cavities.end());
    SliceConfidence& c = out[at[k]];
    // Breath-hold misregistration moves slices up to about 5 mm off the line.
    c.centreLine = confidenceRamp(lineDistance(others, centre[k]), 15.0, 7.0);
    // The better of the two nearest slices: one wrong neighbour does not make a slice unsure.
    const double area = std::min(byDistance[0].second, byDistance[1].second);
    c.neighbours = confidenceRamp(area, std::log(4.0), std::log(2.0));
    if (!slices[at[k]].frames[ed].apicalCap) { // a cap's disk has no wall thickness
      const double wall = std::abs(std::log(std::max(1e-9, wallMm[k]) / std::max(1e-9, median(otherWalls))));
      c.neighbours = std::min(c.neighbours, confidenceRamp(wall, std::log(3.0), std::log(1.6)));
    }
    // A cavity larger than both nearest slices' (the cavity narrows towards the apex, and
    // from slice to slice by well under half): tagged myocardium taken for blood. An apical
    // slice of a small heart whose cavity took in the whole wall had 6 and 24 times theirs.
    if (cavities.size() >= 2)
      c.neighbours = std::min(c.neighbours, confidenceRamp(std::min(cavities[0].second, cavities[1].second),
                                                           std::log(3.0), std::log(1.8)));
  }
  return out;
}

} // namespace tagmesh
