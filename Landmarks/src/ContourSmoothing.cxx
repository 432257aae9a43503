#include "tagmesh/landmarks/ContourSmoothing.h"

#include "tagmesh/landmarks/ContourGaps.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace tagmesh {
namespace {

/// Smooths rows [begin, end) of P (cyclically when `wrap`) into out.
void smoothPiece(const Eigen::MatrixX3d& P, Eigen::Index begin, Eigen::Index end, bool wrap, double sigma,
                 Eigen::MatrixX3d& out)
{
  const Eigen::Index n = end - begin;
  if (n < 5)
    return;
  std::vector<double> s(static_cast<std::size_t>(n) + 1, 0.0); // arc length; s[n]: the closing step
  for (Eigen::Index k = 1; k <= n; ++k)
    s[k] = s[k - 1] + (P.row(begin + k % n) - P.row(begin + k - 1)).norm();
  // A quadratic follows a loop only over a quarter of its radius: small loops (an apical
  // cavity) are smoothed less.
  const double length = s[n];
  if (wrap)
    sigma = std::min(sigma, 0.25 * length / (2 * M_PI));
  // Narrower than a step, the quadratic would only pass through the nearest points.
  if (sigma < length / static_cast<double>(wrap ? n : n - 1))
    return;
  const double reach = 3 * sigma;
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d b = Eigen::Matrix3d::Zero(); // columns: x, y, z
    for (Eigen::Index j = 0; j < n; ++j) {
      double d = s[j] - s[i];
      if (wrap) {
        if (d > length / 2)
          d -= length;
        if (d < -length / 2)
          d += length;
      }
      if (std::abs(d) > reach)
        continue;
      const double w = std::exp(-0.5 * d * d / (sigma * sigma));
      const Eigen::Vector3d basis(1, d, d * d);
      A += w * basis * basis.transpose();
      b += w * basis * P.row(begin + j);
    }
    // Too few neighbours for a quadratic (the ends of a short piece): the point stays.
    Eigen::FullPivLU<Eigen::Matrix3d> lu(A);
    if (lu.rank() < 3)
      continue;
    out.row(begin + i) = lu.solve(b).row(0);
  }
}

} // namespace

Eigen::MatrixX3d smoothContour(const Eigen::MatrixX3d& P, bool closed, double sigma)
{
  Eigen::MatrixX3d out = P;
  const Eigen::Index n = P.rows();
  if (!(sigma > 0) || n < 5)
    return out;
  const std::vector<Eigen::Index> cuts = contourGaps(P, false); // a piece ends after these rows
  const bool wrapGap = (P.row(0) - P.row(n - 1)).norm() > gapThreshold(P);
  if (cuts.empty()) {
    smoothPiece(P, 0, n, closed && !wrapGap, sigma, out);
    return out;
  }
  Eigen::Index begin = 0;
  for (Eigen::Index c : cuts) {
    smoothPiece(P, begin, c + 1, false, sigma, out);
    begin = c + 1;
  }
  smoothPiece(P, begin, n, false, sigma, out);
  return out;
}

} // namespace tagmesh
