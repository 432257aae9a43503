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

Eigen::MatrixXd resampleByArcLength(const Eigen::MatrixXd& P, int count, bool closed)
{
  if (P.rows() < 2)
    throw Error("contour sampling: a contour needs at least 2 points, found " + std::to_string(P.rows()));
  if (count < (closed ? 1 : 2))
    throw Error("contour sampling: sample count must be at least " + std::string(closed ? "1" : "2"));
  if (!P.allFinite())
    throw Error("contour sampling: contour has non-finite coordinates");
  const Eigen::Index n = P.rows();
  const Eigen::Index segments = closed ? n : n - 1;
  std::vector<double> cum(segments + 1, 0.0);
  for (Eigen::Index s = 0; s < segments; ++s)
    cum[s + 1] = cum[s] + (P.row((s + 1) % n) - P.row(s)).norm();
  const double L = cum.back();
  if (!(L > 0))
    throw Error("contour sampling: contour has zero length");
  const double step = closed ? L / count : L / (count - 1);
  Eigen::MatrixXd out(count, P.cols());
  Eigen::Index seg = 0;
  for (int k = 0; k < count; ++k) {
    const double t = std::min(k * step, L);
    while (seg + 1 < segments && cum[seg + 1] < t)
      ++seg;
    const double len = cum[seg + 1] - cum[seg];
    const double a = len > 0 ? (t - cum[seg]) / len : 0.0;
    out.row(k) = (1 - a) * P.row(seg) + a * P.row((seg + 1) % n);
  }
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
