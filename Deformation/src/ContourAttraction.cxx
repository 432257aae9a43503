#include "tagmesh/deformation/ContourAttraction.h"

#include "tagmesh/deformation/Laplacian.h"
#include "tagmesh/segmentation/Error.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tagmesh {
namespace {

struct Nearest {
  double distance = std::numeric_limits<double>::infinity();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d tangent = Eigen::Vector3d::UnitX(); ///< of the nearest segment, unit
  bool atEnd = false; ///< the nearest point is an open curve's end: the curve stops short
};

Nearest nearestOnCurve(const Eigen::Vector3d& p, const Eigen::MatrixX3d& c, bool closed)
{
  Nearest n;
  const Eigen::Index m = c.rows();
  const Eigen::Index segments = closed ? m : m - 1;
  for (Eigen::Index k = 0; k < segments; ++k) {
    const Eigen::Vector3d a = c.row(k), b = c.row((k + 1) % m);
    const Eigen::Vector3d d = b - a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    const Eigen::Vector3d q = a + t * d;
    const double dist = (q - p).norm();
    if (dist < n.distance) {
      n.distance = dist;
      n.point = q;
      if (len2 > 0)
        n.tangent = d / std::sqrt(len2);
      n.atEnd = !closed && ((k == 0 && t == 0.0) || (k == segments - 1 && t == 1.0));
    }
  }
  return n;
}

void checkContours(const std::vector<PlaneContours>& contours)
{
  for (const PlaneContours& s : contours) {
    if (!(s.plane.point.allFinite() && s.plane.normal.allFinite() && std::abs(s.plane.normal.norm() - 1) < 1e-6))
      throw Error("contour attraction: slice " + s.slice + " has no finite plane with a unit normal");
    if (!s.endo.allFinite() || !s.epi.allFinite())
      throw Error("contour attraction: slice " + s.slice + " has non-finite contour points");
  }
}

/// Every crossing of the surface with every slice plane, paired with the nearer wall's
/// nearest point; `limit` drops pairs farther than it.
ContourPairs pairCuts(const TriangleMesh& surface, const std::vector<PlaneContours>& contours, double ambiguity,
                      double limit)
{
  checkContours(contours);
  std::vector<SurfacePoint> points;
  std::vector<Eigen::Vector3d> targets;
  std::vector<double> distances;
  for (const PlaneContours& s : contours) {
    const Eigen::VectorXd h = (surface.V.rowwise() - s.plane.point.transpose()) * s.plane.normal;
    for (Eigen::Index f = 0; f < surface.F.rows(); ++f)
      for (int e = 0; e < 3; ++e) {
        const int a = surface.F(f, e), b = surface.F(f, (e + 1) % 3);
        // Each edge of a closed surface once: in the face where it runs from the lower id.
        if (a > b || (h(a) > 0) == (h(b) > 0))
          continue;
        const double t = h(a) / (h(a) - h(b));
        const Eigen::Vector3d p = (1 - t) * surface.V.row(a).transpose() + t * surface.V.row(b).transpose();
        Nearest walls[2];
        if (s.endo.rows() >= 2)
          walls[0] = nearestOnCurve(p, s.endo, s.closed);
        if (s.epi.rows() >= 2)
          walls[1] = nearestOnCurve(p, s.epi, s.closed);
        const int w = walls[0].distance <= walls[1].distance ? 0 : 1;
        const Nearest& n = walls[w];
        if (!std::isfinite(n.distance) || n.atEnd || n.distance > limit || n.distance > ambiguity * walls[1 - w].distance ||
            (w == 0 && !s.endoIsTarget))
          continue;
        // The triangle must cross the plane along the contour, not across it (within 80
        // degrees): where an LA plane grazes the base cap near a curve's end, the cap's
        // triangles face along the curve, and pulling them onto it folds the rim.
        const Eigen::Vector3d fn = faceNormal(surface, static_cast<int>(f));
        const Eigen::Vector3d inPlane = fn - fn.dot(s.plane.normal) * s.plane.normal;
        const Eigen::Vector3d across = s.plane.normal.cross(n.tangent);
        if (!(inPlane.norm() > 0) || std::abs(inPlane.normalized().dot(across)) < std::cos(80 * M_PI / 180))
          continue;
        // Barycentric coordinates in face f: weight 1-t on a, t on b.
        double bary[3] = {0, 0, 0};
        bary[e] = 1 - t;
        bary[(e + 1) % 3] = t;
        if (n.distance <= s.tolerance)
          continue;
        points.push_back(SurfacePoint::inTriangle(static_cast<int>(f), bary[1], bary[2]));
        targets.push_back(n.point + s.tolerance / n.distance * (p - n.point));
        distances.push_back(n.distance);
      }
  }
  ContourPairs out;
  out.points = std::move(points);
  out.targets.resize(static_cast<Eigen::Index>(targets.size()), 3);
  out.distances.resize(static_cast<Eigen::Index>(targets.size()));
  for (std::size_t k = 0; k < targets.size(); ++k) {
    out.targets.row(static_cast<Eigen::Index>(k)) = targets[k].transpose();
    out.distances(static_cast<Eigen::Index>(k)) = distances[k];
  }
  return out;
}

} // namespace

ContourPairs contourPairs(const TriangleMesh& surface, const std::vector<PlaneContours>& contours,
                          const ContourAttractionOptions& o)
{
  if (!(std::isfinite(o.maxDistance) && o.maxDistance > 0) || !(o.ambiguity > 0 && o.ambiguity <= 1))
    throw Error("contour attraction: the distance limit must be positive and the ambiguity in (0, 1]");
  return pairCuts(surface, contours, o.ambiguity, o.maxDistance);
}

ContourDistance contourDistance(const TriangleMesh& surface, const std::vector<PlaneContours>& contours)
{
  const ContourPairs p = pairCuts(surface, contours, ContourAttractionOptions{}.ambiguity,
                                  std::numeric_limits<double>::infinity());
  ContourDistance d;
  d.points = static_cast<int>(p.distances.size());
  if (d.points > 0) {
    d.mean = p.distances.mean();
    d.max = p.distances.maxCoeff();
  }
  return d;
}

std::vector<PlaneContours> withoutEpicardialTips(const std::vector<PlaneContours>& contours,
                                                 const Eigen::Vector3d& axis, double mm)
{
  if (!(std::isfinite(mm) && mm >= 0) || !axis.allFinite() || !(axis.norm() > 0))
    throw Error("contour attraction: the epicardial tip cut needs mm >= 0 and a finite, non-zero axis");
  if (mm == 0)
    return contours;
  const Eigen::Vector3d a = axis.normalized();
  std::vector<PlaneContours> out;
  for (const PlaneContours& c : contours) {
    if (c.closed || c.epi.rows() == 0) {
      out.push_back(c);
      continue;
    }
    const Eigen::VectorXd z = c.epi * a;
    Eigen::Index tip = 0;
    z.minCoeff(&tip);
    std::vector<Eigen::Index> before, after;
    for (Eigen::Index i = 0; i < c.epi.rows(); ++i)
      if (z(i) >= z(tip) + mm)
        (i < tip ? before : after).push_back(i);
    PlaneContours first = c, second = c;
    first.epi = c.epi(before, Eigen::all);
    second.epi = c.epi(after, Eigen::all);
    second.endoIsTarget = false;
    out.push_back(std::move(first));
    out.push_back(std::move(second));
  }
  return out;
}

} // namespace tagmesh
