#include "tagmesh/landmarks/ContourSampling.h"

#include "tagmesh/segmentation/Error.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tagmesh {

double polylineLength(const Eigen::MatrixXd& P, bool closed)
{
  double L = 0;
  for (Eigen::Index i = 1; i < P.rows(); ++i)
    L += (P.row(i) - P.row(i - 1)).norm();
  if (closed && P.rows() > 1)
    L += (P.row(0) - P.row(P.rows() - 1)).norm();
  return L;
}

std::vector<double> cumulativeArcLength(const Eigen::MatrixXd& P, bool closed)
{
  const Eigen::Index n = P.rows();
  const Eigen::Index segments = closed ? n : n - 1;
  std::vector<double> cum(std::max<Eigen::Index>(segments, 0) + 1, 0.0);
  for (Eigen::Index s = 0; s < segments; ++s)
    cum[s + 1] = cum[s] + (P.row((s + 1) % n) - P.row(s)).norm();
  return cum;
}

ArcPosition arcPosition(const std::vector<double>& cum, double a, bool closed)
{
  const double L = cum.back();
  if (closed) {
    a = std::fmod(a, L);
    if (a < 0)
      a += L;
  } else
    a = std::clamp(a, 0.0, L);
  const auto it = std::upper_bound(cum.begin(), cum.end(), a);
  const int seg = std::clamp(static_cast<int>(it - cum.begin()) - 1, 0, static_cast<int>(cum.size()) - 2);
  const double len = cum[seg + 1] - cum[seg];
  return {seg, len > 0 ? std::clamp((a - cum[seg]) / len, 0.0, 1.0) : 0.0};
}

Eigen::VectorXd pointAt(const Eigen::MatrixXd& P, const ArcPosition& q)
{
  const Eigen::Index n = P.rows();
  return ((1 - q.t) * P.row(q.segment) + q.t * P.row((q.segment + 1) % n)).transpose();
}

Eigen::MatrixXd resampleByArcLength(const Eigen::MatrixXd& P, int count, bool closed)
{
  if (P.rows() < 2)
    throw Error("contour sampling: a contour needs at least 2 points, found " + std::to_string(P.rows()));
  if (count < (closed ? 1 : 2))
    throw Error("contour sampling: sample count must be at least " + std::string(closed ? "1" : "2"));
  if (!P.allFinite())
    throw Error("contour sampling: contour has non-finite coordinates");
  const std::vector<double> cum = cumulativeArcLength(P, closed);
  const double L = cum.back();
  if (!(L > 0))
    throw Error("contour sampling: contour has zero length");
  const double step = closed ? L / count : L / (count - 1);
  Eigen::MatrixXd out(count, P.cols());
  for (int k = 0; k < count; ++k)
    out.row(k) = pointAt(P, arcPosition(cum, k * step, closed)).transpose();
  return out;
}

int sampleCountForSpacing(const Eigen::MatrixXd& P, double spacing, bool closed)
{
  if (!(spacing > 0))
    throw Error("contour sampling: spacing must be positive");
  const double L = polylineLength(P, closed);
  const int n = static_cast<int>(std::lround(L / spacing)) + (closed ? 0 : 1);
  return std::max(n, closed ? 3 : 2);
}

} // namespace tagmesh
