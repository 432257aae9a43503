#include "tagmesh/landmarks/CorrespondingSamples.h"

#include "tagmesh/segmentation/Error.h"

#include <cmath>

namespace tagmesh {

std::vector<ArcPosition> closedContourSamples(const Eigen::MatrixX3d& P, const LVFrame& frame,
                                              const Eigen::Vector3d& centre, int count)
{
  if (P.rows() < 3 || count < 1)
    throw Error("contour sampling: a closed contour needs 3 points and a positive count");
  const Eigen::Index n = P.rows();
  const Eigen::Vector3d w = frame.side(), r = frame.reference;
  double turn = 0; // twice the signed area around the axis
  for (Eigen::Index i = 0; i < n; ++i)
    turn += (P.row(i).transpose() - centre).cross(P.row((i + 1) % n).transpose() - centre).dot(frame.axis);
  const std::vector<double> cum = cumulativeArcLength(P, true);
  const double L = cum.back();
  if (!(L > 0))
    throw Error("contour sampling: contour has zero length");
  // The crossing of the reference half-plane nearest the centre.
  double start = -1, nearest = 1e300;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d a = P.row(i).transpose(), b = P.row((i + 1) % n).transpose();
    const double sa = (a - centre).dot(w), sb = (b - centre).dot(w);
    if ((sa < 0) == (sb < 0) || sa == sb)
      continue;
    const double t = sa / (sa - sb);
    const Eigen::Vector3d x = a + t * (b - a);
    const double along = (x - centre).dot(r);
    if (along > 0 && along < nearest) {
      nearest = along;
      start = cum[i] + t * (cum[i + 1] - cum[i]);
    }
  }
  if (start < 0)
    throw Error("contour sampling: the contour does not surround its centre");
  const double dir = turn >= 0 ? 1.0 : -1.0;
  std::vector<ArcPosition> out;
  for (int k = 0; k < count; ++k)
    out.push_back(arcPosition(cum, start + dir * k * L / count, true));
  return out;
}

Eigen::Vector3d acrossAxis(const LVFrame& frame, const Eigen::Vector3d& planeNormal)
{
  Eigen::Vector3d u = planeNormal.cross(frame.axis);
  if (u.norm() < 1e-9)
    u = frame.reference;
  u.normalize();
  const double angle = std::atan2(u.dot(frame.side()), u.dot(frame.reference));
  return angle <= -M_PI / 2 || angle > M_PI / 2 ? Eigen::Vector3d(-u) : u;
}

bool startsOnReferenceSide(const Eigen::MatrixX3d& P, const LVFrame& frame, const Eigen::Vector3d& planeNormal)
{
  const Eigen::Vector3d u = acrossAxis(frame, planeNormal);
  return (P.row(0).transpose() - frame.base).dot(u) >= (P.row(P.rows() - 1).transpose() - frame.base).dot(u);
}

std::vector<ArcPosition> openContourSamples(const Eigen::MatrixX3d& P, const LVFrame& frame,
                                            const Eigen::Vector3d& planeNormal, int count)
{
  if (P.rows() < 2 || count < 2)
    throw Error("contour sampling: an open contour needs 2 points and a count of at least 2");
  const std::vector<double> cum = cumulativeArcLength(P, false);
  const double L = cum.back();
  if (!(L > 0))
    throw Error("contour sampling: contour has zero length");
  const bool forward = startsOnReferenceSide(P, frame, planeNormal);
  std::vector<ArcPosition> out;
  for (int k = 0; k < count; ++k) {
    const double a = k * L / (count - 1);
    out.push_back(arcPosition(cum, forward ? a : L - a, false));
  }
  return out;
}

std::optional<ArcPosition> apexOfOpenContour(const Eigen::MatrixX3d& P, const LVFrame& frame)
{
  if (P.rows() < 3)
    return std::nullopt;
  const Eigen::VectorXd level = (P.rowwise() - frame.base.transpose()) * frame.axis;
  Eigen::Index tip = 0;
  level.minCoeff(&tip);
  const std::vector<double> cum = cumulativeArcLength(P, false);
  const double L = cum.back();
  if (cum[tip] < 0.2 * L || cum[tip] > 0.8 * L)
    return std::nullopt;
  return ArcPosition{static_cast<int>(tip), 0.0};
}

} // namespace tagmesh
