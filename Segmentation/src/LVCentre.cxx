#include "tagmesh/segmentation/LVCentre.h"

#include "Fourier.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/ShortAxisBoundary.h"

#include <opencv2/imgproc.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace tagmesh {

std::vector<BloodPoolCandidate> bloodPoolCandidates(const FloatImage& detagged, double pixelMm)
{
  cv::Mat m = detail::toMat(detagged), s;
  cv::GaussianBlur(m, s, cv::Size(0, 0), 1.5);
  const FloatImage smooth = detail::toFloatImage(s);
  // Two Otsu levels: air and lung against tissue, then tissue against blood and fat.
  const Eigen::Vector2d mid(0.5 * (smooth.columns - 1), 0.5 * (smooth.rows - 1));
  const double big = std::hypot(smooth.columns, smooth.rows);
  const double t1 = otsuThreshold(smooth, mid, big);
  FloatImage bright = smooth;
  for (float& x : bright.data)
    x = std::max(x, static_cast<float>(t1));
  const double t2 = otsuThreshold(bright, mid, big);
  cv::Mat mask = s > t2;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::vector<BloodPoolCandidate> out;
  const double fov = std::min(smooth.columns, smooth.rows);
  for (const auto& c : contours) {
    const double area = cv::contourArea(c);
    const double areaMm2 = area * pixelMm * pixelMm;
    if (areaMm2 < 80 || areaMm2 > 8000)
      continue;
    const double perimeter = cv::arcLength(c, true);
    std::vector<cv::Point> hull;
    cv::convexHull(c, hull);
    const cv::Moments mo = cv::moments(c);
    if (mo.m00 <= 0)
      continue;
    BloodPoolCandidate b;
    b.centre = {mo.m10 / mo.m00, mo.m01 / mo.m00};
    b.areaMm2 = areaMm2;
    b.circularity = 4 * M_PI * area / std::max(1e-9, perimeter * perimeter);
    b.solidity = area / std::max(1e-9, cv::contourArea(hull));
    const double d = (b.centre - mid).norm() / fov;
    b.score = b.circularity * b.solidity * b.solidity * std::exp(-d * d / (2 * 0.3 * 0.3));
    out.push_back(b);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  return out;
}

std::vector<Eigen::Vector2d> chooseLVCentres(const std::vector<std::vector<BloodPoolCandidate>>& candidates,
                                             const std::vector<SliceGeometry>& geometry,
                                             const std::vector<std::string>& names)
{
  std::vector<Eigen::Vector2d> out;
  for (std::size_t s = 0; s < candidates.size(); ++s) {
    if (candidates[s].empty())
      throw Error(names[s] + ": no blood pool found to seed the LV (pass --seed to give the LV centre)");
    out.push_back(candidates[s].front().centre);
  }
  if (candidates.size() < 3)
    return out;
  // Robust line: fit to all, drop the worst slice while it is more than 10 mm off, refit.
  std::vector<std::size_t> keep(candidates.size());
  for (std::size_t i = 0; i < keep.size(); ++i)
    keep[i] = i;
  Eigen::Vector3d p0, dir;
  auto fit = [&]() {
    Eigen::MatrixX3d P(keep.size(), 3);
    for (std::size_t i = 0; i < keep.size(); ++i)
      P.row(i) = geometry[keep[i]].toPatient(out[keep[i]].x(), out[keep[i]].y()).transpose();
    p0 = P.colwise().mean().transpose();
    const Eigen::MatrixX3d Q = P.rowwise() - p0.transpose();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(Q, Eigen::ComputeThinV);
    dir = svd.matrixV().col(0);
  };
  auto offLine = [&](const Eigen::Vector3d& x) { return ((x - p0) - (x - p0).dot(dir) * dir).norm(); };
  fit();
  while (keep.size() > 3) {
    std::size_t worst = 0;
    double worstDist = -1;
    for (std::size_t i = 0; i < keep.size(); ++i) {
      const double d = offLine(geometry[keep[i]].toPatient(out[keep[i]].x(), out[keep[i]].y()));
      if (d > worstDist) {
        worstDist = d;
        worst = i;
      }
    }
    if (worstDist <= 10.0)
      break;
    keep.erase(keep.begin() + worst);
    fit();
  }
  for (std::size_t s = 0; s < candidates.size(); ++s) {
    double best = 1e300;
    for (const auto& c : candidates[s]) {
      const double d = offLine(geometry[s].toPatient(c.centre.x(), c.centre.y()));
      if (d < best) {
        best = d;
        out[s] = c.centre;
      }
    }
  }
  return out;
}

} // namespace tagmesh
