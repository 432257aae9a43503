#include "tagmesh/segmentation/LVCentre.h"

#include "Fourier.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/ShortAxisBoundary.h"

#include <opencv2/imgproc.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace tagmesh {

namespace {

// Per component of `mask` (`labels` from cv::connectedComponents, `n` of them with the
// background 0): its pixel farthest from the background, the centre of its largest inscribed
// disc.
std::vector<cv::Point> inscribedCentres(const cv::Mat& mask, const cv::Mat& labels, int n)
{
  cv::Mat dist;
  cv::distanceTransform(mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  std::vector<float> best(n, -1.0f);
  std::vector<cv::Point> at(n);
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x) {
      const int l = labels.at<int>(y, x);
      if (l > 0 && dist.at<float>(y, x) > best[l]) {
        best[l] = dist.at<float>(y, x);
        at[l] = {x, y};
      }
    }
  return at;
}

constexpr double kLargestPoolMm2 = 8000; // a blood pool larger than this is not one

// The bright round regions of `smooth` above `level`, unsorted, scored nearer the image
// centre `mid` higher.
std::vector<BloodPoolCandidate> candidatesAbove(const cv::Mat& smooth, double level, const Eigen::Vector2d& mid,
                                                double pixelMm)
{
  cv::Mat mask = smooth > level;
  cv::Mat labels;
  const int components = cv::connectedComponents(mask, labels, 8, CV_32S);
  const std::vector<cv::Point> inscribed = inscribedCentres(mask, labels, components);
  // Every region's outer boundary, also of those lying in another's hole (the pool inside a
  // ring of bright fat or of tags joined around the heart).
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(mask, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  std::vector<BloodPoolCandidate> out;
  const double fov = std::min(smooth.cols, smooth.rows);
  for (std::size_t i = 0; i < contours.size(); ++i) {
    if (hierarchy[i][3] >= 0)
      continue; // a hole's boundary
    const std::vector<cv::Point>& c = contours[i];
    const double area = cv::contourArea(c);
    const double areaMm2 = area * pixelMm * pixelMm;
    if (areaMm2 < 80 || areaMm2 > kLargestPoolMm2)
      continue;
    const double perimeter = cv::arcLength(c, true);
    std::vector<cv::Point> hull;
    cv::convexHull(c, hull);
    const cv::Moments mo = cv::moments(c);
    if (mo.m00 <= 0)
      continue;
    BloodPoolCandidate b;
    b.centre = {mo.m10 / mo.m00, mo.m01 / mo.m00};
    // The centroid of a blob that is not one round pool (the LV and RV pools joined across a
    // thin septum, untagged at end-diastole) lies between its parts, and the rays from it
    // found the RV: take the centre of its largest inscribed disc, inside the LV, instead.
    const cv::Point in = inscribed[labels.at<int>(c.front())];
    const double radius = std::sqrt(area / M_PI);
    if ((b.centre - Eigen::Vector2d(in.x, in.y)).norm() > 0.25 * radius)
      b.centre = Eigen::Vector2d(in.x, in.y);
    b.areaMm2 = areaMm2;
    b.circularity = 4 * M_PI * area / std::max(1e-9, perimeter * perimeter);
    b.solidity = area / std::max(1e-9, cv::contourArea(hull));
    const double d = (b.centre - mid).norm() / fov;
    b.score = b.circularity * b.solidity * b.solidity * std::exp(-d * d / (2 * 0.3 * 0.3));
    out.push_back(b);
  }
  return out;
}

} // namespace

std::vector<BloodPoolCandidate> bloodPoolCandidates(const FloatImage& detagged, double pixelMm)
{
  cv::Mat m = detail::toMat(detagged), s;
  cv::GaussianBlur(m, s, cv::Size(0, 0), 1.5);
  const FloatImage smooth = detail::toFloatImage(s);
  // Two Otsu levels: air and lung against tissue, then tissue against blood and fat.
  const Eigen::Vector2d mid(0.5 * (smooth.columns - 1), 0.5 * (smooth.rows - 1));
  const double big = std::hypot(smooth.columns, smooth.rows);
  const double level = otsuThreshold(smooth, mid, big);
  FloatImage bright = smooth;
  for (float& x : bright.data)
    x = std::max(x, static_cast<float>(level));
  std::vector<BloodPoolCandidate> out = candidatesAbove(s, otsuThreshold(bright, mid, big), mid, pixelMm);
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  return out;
}

std::vector<BloodPoolCandidate> clickedCandidate(const std::vector<BloodPoolCandidate>& automatic,
                                                 const Eigen::Vector2d& point, double pixelMm)
{
  for (const BloodPoolCandidate& c : automatic) // best first
    if ((c.centre - point).norm() * pixelMm <= std::max(10.0, std::sqrt(c.areaMm2 / M_PI))) {
      BloodPoolCandidate chosen = c;
      chosen.score = 1;
      return {chosen};
    }
  return {BloodPoolCandidate{point, 0, 1, 1, 1}};
}

namespace {

struct Line {
  Eigen::Vector3d p0, dir;
  double distance(const Eigen::Vector3d& x) const { return ((x - p0) - (x - p0).dot(dir) * dir).norm(); }
};

constexpr double kInlierMm = 10.0;     // a slice's centre this close to the line is on it

// The line's support: over the slices, the best score of a candidate within kInlierMm of it,
// times how near it is (1 on the line, 0 at kInlierMm), summed. The LV is the roundest pool on
// most slices; the RV lines up too, and an oblique line half way between the two must not
// collect both. Then the sum of the nearest distances, capped.
std::pair<double, double> support(const Line& line, const std::vector<std::vector<Eigen::Vector3d>>& points,
                                  const std::vector<std::vector<double>>& scores)
{
  double score = 0, cost = 0;
  for (std::size_t s = 0; s < points.size(); ++s) {
    double best = 0, nearest = kInlierMm;
    for (std::size_t k = 0; k < points[s].size(); ++k) {
      const double d = line.distance(points[s][k]);
      nearest = std::min(nearest, d);
      if (d < kInlierMm)
        best = std::max(best, scores[s][k] * (1 - d / kInlierMm));
    }
    score += best;
    cost += nearest;
  }
  return {score, cost};
}

// Least-squares line through the nearest candidate of each slice on `line`.
Line refit(const Line& line, const std::vector<std::vector<Eigen::Vector3d>>& points)
{
  std::vector<Eigen::Vector3d> on;
  for (const auto& slice : points) {
    const Eigen::Vector3d* best = nullptr;
    for (const auto& x : slice)
      if (line.distance(x) < kInlierMm && (!best || line.distance(x) < line.distance(*best)))
        best = &x;
    if (best)
      on.push_back(*best);
  }
  if (on.size() < 2)
    return line;
  Eigen::MatrixX3d P(on.size(), 3);
  for (std::size_t i = 0; i < on.size(); ++i)
    P.row(i) = on[i].transpose();
  Line out;
  out.p0 = P.colwise().mean().transpose();
  const Eigen::MatrixX3d Q = P.rowwise() - out.p0.transpose();
  out.dir = Eigen::JacobiSVD<Eigen::MatrixXd>(Q, Eigen::ComputeThinV).matrixV().col(0);
  return out;
}

// Pixel where the line meets the slice's plane; none when it runs along it or off the image.
std::optional<Eigen::Vector2d> axisCrossing(const Line& line, const SliceGeometry& g)
{
  const double along = line.dir.dot(g.normal());
  if (std::abs(along) < 1e-6)
    return std::nullopt;
  const Eigen::Vector3d x = line.p0 + ((g.origin - line.p0).dot(g.normal()) / along) * line.dir;
  const Eigen::Vector3d p = g.toPixel(x);
  if (p.x() < 0 || p.y() < 0 || p.x() > g.columns - 1 || p.y() > g.rows - 1)
    return std::nullopt;
  return p.head<2>();
}

} // namespace

std::vector<std::optional<Eigen::Vector2d>>
chooseLVCentres(const std::vector<std::vector<BloodPoolCandidate>>& candidates,
                const std::vector<SliceGeometry>& geometry, const std::vector<std::string>& names)
{
  std::vector<std::optional<Eigen::Vector2d>> out(candidates.size());
  std::vector<std::vector<Eigen::Vector3d>> points(candidates.size()); // patient mm
  std::vector<std::vector<double>> scores(candidates.size());
  int withCandidates = 0;
  for (std::size_t s = 0; s < candidates.size(); ++s) {
    if (candidates[s].empty())
      continue;
    out[s] = candidates[s].front().centre;
    ++withCandidates;
    for (std::size_t k = 0; k < candidates[s].size(); ++k) {
      points[s].push_back(geometry[s].toPatient(candidates[s][k].centre.x(), candidates[s][k].centre.y()));
      scores[s].push_back(candidates[s][k].score);
    }
  }
  if (withCandidates == 0 && !candidates.empty())
    throw Error((candidates.size() == 1 ? names.front() : "every short-axis slice") +
                ": no blood pool found to seed the LV (pass --seed to give the LV centre)");
  if (withCandidates < 3)
    return out;
  // The LV axis: of the lines through two candidates of two slices, running within 30 degrees
  // of the slices' normal (the short-axis stack is planned across the LV's axis), the one with the most support (then the nearest). One decoy,
  // however bright or far, cannot tilt it (a least-squares line through the best candidates
  // can be pulled onto the decoy).
  const Eigen::Vector3d normal = geometry.front().normal();
  Line best;
  std::pair<double, double> bestSupport{-1, 0};
  for (std::size_t a = 0; a < points.size(); ++a)
    for (std::size_t b = a + 1; b < points.size(); ++b)
      for (const auto& x : points[a])
        for (const auto& y : points[b]) {
          if ((y - x).norm() < 1e-9)
            continue;
          const Line line{x, (y - x).normalized()};
          if (std::abs(line.dir.dot(normal)) < std::cos(30.0 * M_PI / 180.0))
            continue;
          const auto sup = support(line, points, scores);
          if (sup.first > bestSupport.first || (sup.first == bestSupport.first && sup.second < bestSupport.second)) {
            best = line;
            bestSupport = sup;
          }
        }
  if (bestSupport.first <= 0)
    return out; // no two slices line up along the axis: each keeps its best candidate
  const Line axis = refit(best, points);
  for (std::size_t s = 0; s < candidates.size(); ++s) {
    out[s].reset();
    for (const auto& c : candidates[s]) // the first (best) on the axis
      if (axis.distance(geometry[s].toPatient(c.centre.x(), c.centre.y())) < kInlierMm) {
        out[s] = c.centre;
        break;
      }
    if (!out[s]) // no pool of this slice lies on the axis: where the axis crosses the slice
      out[s] = axisCrossing(axis, geometry[s]);
  }
  return out;
}

} // namespace tagmesh
