#include "tagmesh/landmarks/ApicalRings.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>

namespace tagmesh {

namespace {

// Where an open polyline crosses the plane {x : (x - p) . n = 0}.
std::vector<Eigen::Vector3d> crossings(const Eigen::MatrixX3d& curve, const Eigen::Vector3d& p, const Eigen::Vector3d& n)
{
  std::vector<Eigen::Vector3d> out;
  for (Eigen::Index i = 0; i + 1 < curve.rows(); ++i) {
    const double a = (curve.row(i).transpose() - p).dot(n), b = (curve.row(i + 1).transpose() - p).dot(n);
    if ((a < 0) != (b < 0) && a != b)
      out.push_back(curve.row(i).transpose() + a / (a - b) * (curve.row(i + 1) - curve.row(i)).transpose());
  }
  return out;
}

// One wall's ring at the level plane (p, n); empty when fewer than two slices cross it twice.
Eigen::MatrixX3d ring(const std::vector<const SliceContours*>& la, bool endo, const Eigen::Vector3d& p,
                      const Eigen::Vector3d& n, const Eigen::Vector3d& e1, const Eigen::Vector3d& e2, int samples)
{
  // Per slice: the in-plane direction of its line and the two outermost crossings.
  std::vector<Eigen::Vector2d> dirs, mids, pts;
  for (const SliceContours* s : la) {
    const std::vector<Eigen::Vector3d> x = crossings(endo ? s->endo : s->epi, p, n);
    if (x.size() < 2)
      continue;
    const Eigen::Vector3d d3 = n.cross(s->normal).normalized();
    const Eigen::Vector2d d(d3.dot(e1), d3.dot(e2));
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    Eigen::Vector2d a, b;
    for (const Eigen::Vector3d& q : x) {
      const Eigen::Vector2d q2((q - p).dot(e1), (q - p).dot(e2));
      const double t = q2.dot(d);
      if (t < lo)
        lo = t, a = q2;
      if (t > hi)
        hi = t, b = q2;
    }
    dirs.push_back(d);
    mids.push_back(0.5 * (a + b));
    pts.push_back(a);
    pts.push_back(b);
  }
  if (dirs.size() < 2)
    return {};
  // The centre: along each slice's line, half-way between its two crossings.
  Eigen::MatrixXd A(dirs.size(), 2);
  Eigen::VectorXd rhs(dirs.size());
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    A.row(i) = dirs[i].transpose();
    rhs(i) = dirs[i].dot(mids[i]);
  }
  const Eigen::Vector2d c = A.colPivHouseholderQr().solve(rhs);
  // r(theta) by least squares, the cos/sin terms damped so that two perpendicular planes
  // (where sin 2theta vanishes at every crossing) give the ellipse through the four points.
  Eigen::MatrixXd B(pts.size() + 2, 3);
  Eigen::VectorXd r(pts.size() + 2);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector2d v = pts[i] - c;
    const double th = std::atan2(v.y(), v.x());
    B.row(i) << 1, std::cos(2 * th), std::sin(2 * th);
    r(i) = v.norm();
  }
  B.row(pts.size()) << 0, 1e-3, 0;
  B.row(pts.size() + 1) << 0, 0, 1e-3;
  r(pts.size()) = r(pts.size() + 1) = 0;
  const Eigen::Vector3d k = B.colPivHouseholderQr().solve(r);
  Eigen::MatrixX3d out(samples, 3);
  for (int i = 0; i < samples; ++i) {
    const double th = 2 * M_PI * i / samples;
    const double rad = k(0) + k(1) * std::cos(2 * th) + k(2) * std::sin(2 * th);
    out.row(i) = (p + (c.x() + rad * std::cos(th)) * e1 + (c.y() + rad * std::sin(th)) * e2).transpose();
  }
  return out;
}

} // namespace

std::vector<SliceContours> apicalRings(const std::vector<SliceContours>& slices, const LVFrame& frame,
                                       const ApicalRingOptions& o)
{
  std::vector<const SliceContours*> la;
  double lastSa = std::numeric_limits<double>::max();
  for (const SliceContours& s : slices) {
    if (s.closed())
      lastSa = std::min(lastSa, frame.local(s.planePoint).z());
    else
      la.push_back(&s);
  }
  std::vector<SliceContours> out;
  if (la.size() < 2 || lastSa == std::numeric_limits<double>::max() || !frame.lengthKnown)
    return out;
  const Eigen::Vector3d n = frame.axis, e1 = frame.reference, e2 = frame.side();
  for (double z = lastSa - o.spacing; z > -frame.length + o.apexMargin; z -= o.spacing) {
    const Eigen::Vector3d p = frame.fromLocal(Eigen::Vector3d(0, 0, z));
    SliceContours s;
    s.slice = "ring" + std::to_string(out.size() + 1);
    s.role = SliceRole::SA;
    s.planePoint = p;
    s.normal = n;
    s.endo = ring(la, true, p, n, e1, e2, o.samples);
    s.epi = ring(la, false, p, n, e1, e2, o.samples);
    if (s.endo.rows() || s.epi.rows())
      out.push_back(std::move(s));
  }
  return out;
}

} // namespace tagmesh
