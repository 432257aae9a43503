#include "tagmesh/segmentation/ShortAxisBoundary.h"

#include "Fourier.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/HalfLevelBias.h"
#include "tagmesh/segmentation/HalfLevelEdge.h"
#include "tagmesh/segmentation/PolarPath.h"
#include "tagmesh/segmentation/RayProfiles.h"
#include "tagmesh/segmentation/Median.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace tagmesh {
namespace {

constexpr double kFar = 1e6; // cost of a forbidden sample

FloatImage smoothed(const FloatImage& image, double sigma)
{
  if (!(sigma > 0))
    return image;
  cv::Mat s;
  cv::GaussianBlur(detail::toMat(image), s, cv::Size(0, 0), sigma);
  return detail::toFloatImage(s);
}

// The level 1.5-3 px beyond sample n of a ray (past the epicardium: lung, fat, RV blood);
// `otherwise` where the ray ends first.
double levelBeyond(const std::vector<double>& profile, int n, int last, double dr, double otherwise)
{
  std::vector<double> beyond;
  for (int m = n + static_cast<int>(1.5 / dr); m <= std::min(last, n + static_cast<int>(3.0 / dr)); ++m)
    beyond.push_back(profile[m]);
  return beyond.empty() ? otherwise : median(beyond);
}

} // namespace

double otsuThreshold(const FloatImage& image, const Eigen::Vector2d& c, double radius)
{
  std::vector<double> v;
  for (int y = std::max(0, int(c.y() - radius)); y <= std::min(image.rows - 1, int(c.y() + radius)); ++y)
    for (int x = std::max(0, int(c.x() - radius)); x <= std::min(image.columns - 1, int(c.x() + radius)); ++x)
      if ((Eigen::Vector2d(x, y) - c).squaredNorm() <= radius * radius)
        v.push_back(image.at(x, y));
  if (v.size() < 2)
    return v.empty() ? 0.0 : v.front();
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  const double a = *lo, b = *hi;
  if (b <= a)
    return a;
  constexpr int bins = 256;
  std::vector<double> hist(bins, 0);
  for (double x : v)
    hist[std::min(bins - 1, static_cast<int>((x - a) / (b - a) * bins))] += 1;
  double total = 0, sumAll = 0;
  for (int i = 0; i < bins; ++i) {
    total += hist[i];
    sumAll += i * hist[i];
  }
  double w0 = 0, sum0 = 0, best = -1;
  int arg = bins / 2;
  for (int i = 0; i < bins - 1; ++i) {
    w0 += hist[i];
    sum0 += i * hist[i];
    const double w1 = total - w0;
    if (w0 == 0 || w1 == 0)
      continue;
    const double m0 = sum0 / w0, m1 = (sumAll - sum0) / w1;
    const double between = w0 * w1 * (m0 - m1) * (m0 - m1);
    if (between > best) {
      best = between;
      arg = i;
    }
  }
  return a + (arg + 1.0) * (b - a) / bins;
}

ShortAxisBoundary shortAxisBoundary(const FloatImage& detagged, const Eigen::Vector2d& centre, double pixelMm,
                                    const ShortAxisBoundaryOptions& o, const ShortAxisBoundary* previous)
{
  if (!detagged.inside(centre.x(), centre.y()))
    throw Error("short-axis boundary: LV centre (" + std::to_string(centre.x()) + ", " + std::to_string(centre.y()) +
                ") lies outside the image");
  if (!(pixelMm > 0) || o.rays < 8 || !(o.radialStep > 0))
    throw Error("short-axis boundary: invalid options");
  const FloatImage img = smoothed(detagged, o.smoothingSigma);
  ShortAxisBoundary out;
  out.centre = centre;
  const double dr = o.radialStep;
  const int N = static_cast<int>(o.maxRadiusMm / pixelMm / dr);
  const int K = o.rays;
  std::vector<Eigen::Vector2d> dirs(K);
  const bool closed = o.spanDeg >= 360;
  for (int k = 0; k < K; ++k) {
    const double a = (o.startAngleDeg + (closed ? 360.0 * k / K : o.spanDeg * k / (K - 1))) * M_PI / 180.0;
    dirs[k] = {std::cos(a), std::sin(a)};
  }
  out.endo.closed = out.epi.closed = closed;
  // Profiles and radial gradients; samples off the image are forbidden.
  const RayProfiles profiles = rayProfiles(img, centre, dirs, dr, N);
  const std::vector<std::vector<double>>& I = profiles.samples;
  const std::vector<int>& last = profiles.last;
  std::vector<std::vector<double>> G(K, std::vector<double>(N, 0));
  for (int k = 0; k < K; ++k)
    for (int n = 1; n + 1 < N; ++n)
      G[k][n] = (I[k][n + 1] - I[k][n - 1]) / (2 * dr);
  std::vector<double> core;
  for (int k = 0; k < K; ++k)
    for (int n = 0; n * dr <= 2.0 && n < N; ++n)
      core.push_back(I[k][n]);
  out.bloodLevel = median(core);
  out.threshold = otsuThreshold(img, centre, std::min<double>(N * dr, 35.0 / pixelMm));
  const double contrast = std::max(1e-9, std::abs(out.bloodLevel - out.threshold));
  const double gScale = contrast; // a full blood/tissue step over about two pixels
  const int maxJump = std::max(1, static_cast<int>(std::ceil(1.0 / dr)));
  // The endocardium's jump limit per ray: wider near the middle of an open span (the apex).
  std::vector<int> endoJumps(K, maxJump);
  for (int k = 0; k < K && !closed; ++k)
    if (std::abs(o.spanDeg * (k / (K - 1.0) - 0.5)) <= o.apexJumpDeg)
      endoJumps[k] = std::max(1, static_cast<int>(std::ceil(o.apexJumpPx / dr)));
  const double stepCost = 0.02;
  const double band = o.bandMm / pixelMm;
  auto priorRadius = [&](const Contour2D& c, int k) {
    return c.empty() ? -1.0 : rayContourDistance(c, centre, dirs[k]);
  };

  // Endocardium: falling edge with blood inside.
  std::vector<int> endoPath(K, 0);
  const bool hasPool = o.cavity && out.bloodLevel > out.threshold && (!previous || !previous->endo.empty());
  if (hasPool) {
    std::vector<std::vector<double>> C(K, std::vector<double>(N, kFar));
    for (int k = 0; k < K; ++k) {
      const double prior = previous ? priorRadius(previous->endo, k) : -1.0;
      int tissue = 0;
      for (int n = 0; n <= last[k]; ++n) {
        const double r = n * dr;
        if (n > 0 && I[k][n - 1] < out.threshold)
          ++tissue;
        if (r < 1.5 || (prior > 0 && std::abs(r - prior) > band))
          continue;
        // Tissue crossed costs only beyond the edge's own width: counted from its first
        // sample, it pulled the contour a quarter pixel into the blood pool on ExampleData.
        C[k][n] = G[k][n] / gScale + 0.5 * std::max(0.0, tissue * dr - o.edgeWidthPx);
      }
    }
    endoPath = minimalPolarPath(C, endoJumps, stepCost, closed);
    for (int k = 0; k < K; ++k)
      out.endo.points.push_back(centre + endoPath[k] * dr * dirs[k]);
  }
  // Epicardium: an edge of either sign (lung and mediastinum are darker, RV blood and fat
  // brighter) between the wall thickness limits beyond the endocardium.
  const int tMin = static_cast<int>(o.minWallMm / pixelMm / dr), tMax = static_cast<int>(o.maxWallMm / pixelMm / dr);
  const int t0 = hasPool || !o.cavity ? tMin : static_cast<int>(1.5 / dr); // a cap: no nearer than its least
  // Rays cross the wall at their own angle (steeply near the base ends of a long-axis
  // slice), so the shape coupling compares the thickness across the wall: along the ray
  // times the sine of the angle between ray and endocardium, whose direction is taken over
  // three rays either side.
  std::vector<double> across(K, 1.0);
  if (hasPool)
    for (int k = 0; k < K; ++k) {
      const int a = closed ? (k + K - 3) % K : std::max(0, k - 3), b = closed ? (k + 3) % K : std::min(K - 1, k + 3);
      const Eigen::Vector2d t = out.endo.points[b] - out.endo.points[a];
      if (t.norm() > 0)
        across[k] = std::max(0.3, std::abs(dirs[k].x() * t.y() - dirs[k].y() * t.x()) / t.norm());
    }
  // Where each ray enters the wall (past the endocardial edge), and what is brighter than
  // wall: half way from the wall just beyond the endocardium (past the edge's tail, over
  // the least wall thickness) to the blood threshold, and at least three of that wall's
  // median deviations above it. Fat is tagged at end-diastole and thin layers are partial-
  // volumed, both under the blood threshold; half way to the blood level itself lost most of
  // what the rule gains on realism phantoms.
  std::vector<int> inWall(K);
  std::vector<double> nearWall;
  const int edgeTail = static_cast<int>(1.0 / dr); // the endocardial edge still falls a pixel on
  for (int k = 0; k < K; ++k) {
    inWall[k] = hasPool ? endoPath[k] : (o.cavity ? 0 : t0);
    while (o.cavity && inWall[k] < last[k] && I[k][inWall[k]] >= out.threshold)
      ++inWall[k];
    const int from = o.cavity ? inWall[k] + edgeTail : 0; // a cap's wall: its disk within its least radius
    for (int n = from; n < std::min(last[k] + 1, o.cavity ? from + tMin : t0); ++n)
      nearWall.push_back(I[k][n]);
  }
  const double wallNearEndo = nearWall.empty() ? out.threshold : median(nearWall);
  std::vector<double> spread;
  for (double x : nearWall)
    spread.push_back(std::abs(x - wallNearEndo));
  // A cap has no blood to be under: brighter than its disk's spread.
  const double brightCut = !o.cavity ? wallNearEndo + 3 * median(spread)
                           : wallNearEndo < out.threshold
                               ? std::max(0.5 * (wallNearEndo + out.threshold), wallNearEndo + 3 * median(spread))
                               : out.threshold;
  // Bright samples (fat, RV blood) once the ray is in the wall: the epicardium is the first
  // edge out of the myocardium, not the stronger outer edge of a fat layer beyond. A layer is
  // a run of bright samples; each run costs its length beyond the edge's own rise (noise and
  // tag residue in the wall make short runs only). layerBefore[k][n]: px of layer before n.
  std::vector<std::vector<double>> layerBefore(K);
  for (int k = 0; k < K; ++k) {
    layerBefore[k].assign(last[k] + 2, 0.0);
    double closed = 0;
    int run = 0;
    for (int n = inWall[k]; n <= last[k]; ++n) {
      if (I[k][n] >= brightCut) {
        ++run;
      } else {
        closed += std::max(0.0, run * dr - o.brightWidthPx);
        run = 0;
      }
      layerBefore[k][n + 1] = closed + std::max(0.0, run * dr - o.brightWidthPx);
    }
  }
  // The tail of the endocardial edge, where |gradient| still falls away from it (wide at wide
  // tag spacings, blurred by the de-tagging notches), is no epicardial edge. A cap's from its
  // least radius: the blur of a cavity ending within the slab.
  std::vector<int> tailEnd(K);
  for (int k = 0; k < K; ++k) {
    int& e = tailEnd[k];
    e = (o.cavity ? (hasPool ? endoPath[k] : 0) : t0) + 1;
    while ((hasPool || !o.cavity) && e + 1 <= last[k] && std::abs(G[k][e + 1]) <= std::abs(G[k][e]))
      ++e;
  }
  // With epicardialEdgeScale, the epicardium's edges on their own scale: its typical edge
  // (the median over rays of the steepest sample in reach past that tail) gains 0.5, as a
  // full blood/tissue step does at the endocardium.
  double epiScale = gScale;
  if (o.epicardialEdgeScale) {
    std::vector<double> peaks;
    for (int k = 0; k < K; ++k) {
      const int n0 = hasPool ? endoPath[k] : 0;
      double peak = 0;
      for (int n = std::max(n0 + t0, tailEnd[k]); n <= std::min(n0 + tMax, last[k]); ++n)
        peak = std::max(peak, std::abs(G[k][n]));
      peaks.push_back(peak);
    }
    epiScale = std::clamp(2 * median(peaks), 1e-9, gScale);
  }
  // Two passes: the second pulls each ray's thickness towards the first pass's median
  // thickness (myocardium is about as thick all round), against weak edges of neighbours.
  std::vector<int> wall;
  double typicalThickness = o.expectedWallMm > 0 ? o.expectedWallMm / pixelMm / dr : -1;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::vector<double>> C(K, std::vector<double>(tMax + 1, kFar));
    for (int k = 0; k < K; ++k) {
      const int n0 = hasPool ? endoPath[k] : 0;
      const double prior = previous ? priorRadius(previous->epi, k) : -1.0;
      for (int t = t0; t <= tMax && n0 + t <= last[k]; ++t) {
        const int n = n0 + t;
        if (prior > 0 && std::abs(n * dr - prior) > band)
          continue;
        const double g = std::abs(G[k][n]);
        double c = -(n < tailEnd[k] ? 0.25 * g : g) / epiScale + layerBefore[k][n];
        if (typicalThickness > 0) {
          const double d = (t * across[k] - typicalThickness) / typicalThickness;
          c += o.thicknessWeight * d * d;
        }
        C[k][t] = c;
      }
    }
    wall = minimalPolarPath(C, std::max(1, maxJump / 2), 4 * stepCost, closed);
    std::vector<double> th(K);
    for (int k = 0; k < K; ++k)
      th[k] = wall[k] * across[k];
    typicalThickness = std::max(1.0, median(th));
  }
  std::vector<double> wallSamples;
  for (int k = 0; k < K; ++k) {
    const int n0 = hasPool ? endoPath[k] : 0;
    out.epi.points.push_back(centre + (n0 + wall[k]) * dr * dirs[k]);
    const std::vector<double> ray = wallMiddle(I[k], n0, wall[k]);
    out.rayWallLevels.push_back(median(ray));
    wallSamples.insert(wallSamples.end(), ray.begin(), ray.end());
  }
  out.wallLevel = median(wallSamples);
  // The endocardium moved to its half level (HalfLevelEdge.h): between the ray's blood
  // plateau 1.5-3 px inside and its wall level, unless they differ by little; at most the
  // window across the wall (a ray running along it near a long-axis base moves along the
  // wall: the ends flared out into the atrium). The pool's centre as the blood level,
  // brighter where a cavity ends within the slab, moved ExampleData's endocardia 0.1 mm
  // further in. Not the epicardium: a wall of a few pixels blurred by the de-tagging has no
  // plateau on either side (its middle still falls from the blood), nor has an oblique
  // apical epicardium's ramp near it; the half level there lost 0.1-0.2 mm.
  if (hasPool && o.halfLevelWindowPx > 0) {
    std::vector<int> window(K);
    for (int k = 0; k < K; ++k)
      window[k] = std::max(1, static_cast<int>(std::lround(o.halfLevelWindowPx * across[k] / dr)));
    std::vector<double> at = halfLevelEndocardium(I, endoPath, out.rayWallLevels, window, last, dr, out.bloodLevel,
                                                  o.halfLevelMinContrast * contrast);
    if (o.halfLevelBias && closed) {
      WallModel m;
      m.centre = centre;
      m.startAngleDeg = o.startAngleDeg;
      m.blood = out.bloodLevel;
      m.wall = out.rayWallLevels;
      for (int k = 0; k < K; ++k) {
        m.endo.push_back(at[k] * dr);
        m.epi.push_back((endoPath[k] + wall[k]) * dr);
        m.outside.push_back(levelBeyond(I[k], endoPath[k] + wall[k], last[k], dr, out.rayWallLevels[k]));
      }
      const auto filters = [&](const FloatImage& drawn) { return smoothed(drawn, o.smoothingSigma); };
      at = lessHalfLevelBias(at, m, filters, window, dr, o.halfLevelMinContrast * contrast);
    }
    for (int k = 0; k < K; ++k)
      out.endo.points[k] = centre + at[k] * dr * dirs[k];
  }
  return out;
}

} // namespace tagmesh
