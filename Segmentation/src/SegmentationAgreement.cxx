#include "tagmesh/segmentation/SegmentationAgreement.h"

#include "tagmesh/segmentation/Contour2D.h"
#include "tagmesh/segmentation/Error.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace tagmesh {
namespace {

using Key = std::pair<std::string, int>;
using Curve = std::vector<Eigen::Vector2d>;

struct Walls {
  Curve endo, epi;
};

std::map<Key, Walls> byFrame(const std::vector<ContourPoint>& pts)
{
  std::map<Key, std::vector<const ContourPoint*>> tmp;
  for (const auto& p : pts) {
    if (!p.hasPixel())
      throw Error("contour comparison: slice " + p.slice + " frame " + std::to_string(p.frame) +
                  " has no pixel coordinates (u, v)");
    tmp[{p.slice, p.frame}].push_back(&p);
  }
  std::map<Key, Walls> out;
  for (auto& [k, v] : tmp) {
    std::stable_sort(v.begin(), v.end(), [](auto a, auto b) { return a->index < b->index; });
    for (const ContourPoint* p : v)
      (p->label == "endo" ? out[k].endo : out[k].epi).emplace_back(p->u, p->v);
  }
  return out;
}

bool isClosed(const Curve& c)
{
  if (c.size() < 3)
    return false;
  double step = 0;
  for (std::size_t i = 1; i < c.size(); ++i)
    step += (c[i] - c[i - 1]).norm();
  step /= (c.size() - 1);
  return (c.front() - c.back()).norm() <= 2.5 * step;
}

// A one-point curve (a contour reduced to a dot) has no edge: its distance is to the point.
double pointToCurve(const Eigen::Vector2d& p, const Contour2D& c)
{
  return c.points.size() == 1 ? (p - c.points[0]).norm() : contourDistance(c, p);
}

double meanDistance(const Curve& a, const Curve& b)
{
  if (a.empty() || b.empty())
    return a.empty() && b.empty() ? 0.0 : 1e9;
  const Contour2D ca{a, isClosed(a)}, cb{b, isClosed(b)};
  double s = 0;
  for (const auto& p : a)
    s += pointToCurve(p, cb);
  for (const auto& p : b)
    s += pointToCurve(p, ca);
  return s / (a.size() + b.size());
}

// Myocardium mask at `scale` times the pixel resolution inside the given bounding box.
cv::Mat myocardium(const Walls& w, const cv::Rect2d& box, int scale)
{
  cv::Mat m = cv::Mat::zeros(static_cast<int>(box.height * scale) + 1, static_cast<int>(box.width * scale) + 1, CV_8U);
  auto poly = [&](const Curve& c) {
    std::vector<cv::Point> p;
    for (const auto& q : c)
      p.emplace_back(static_cast<int>(std::lround((q.x() - box.x) * scale)),
                     static_cast<int>(std::lround((q.y() - box.y) * scale)));
    return std::vector<std::vector<cv::Point>>{p};
  };
  if (isClosed(w.epi))
    cv::fillPoly(m, poly(w.epi), 255);
  if (isClosed(w.endo))
    cv::fillPoly(m, poly(w.endo), 0);
  return m;
}

} // namespace

std::vector<ContourAgreement> compareContours(const std::vector<ContourPoint>& result,
                                              const std::vector<ContourPoint>& reference)
{
  const auto res = byFrame(result), ref = byFrame(reference);
  std::map<Key, ContourAgreement> out;
  for (const auto& [k, w] : ref) {
    out[k].inReference = !w.epi.empty() || !w.endo.empty();
  }
  for (const auto& [k, w] : res)
    out[k].inResult = !w.epi.empty() || !w.endo.empty();
  std::vector<ContourAgreement> list;
  for (auto& [k, a] : out) {
    a.slice = k.first;
    a.frame = k.second;
    const Walls empty;
    const Walls& r = res.count(k) ? res.at(k) : empty;
    const Walls& t = ref.count(k) ? ref.at(k) : empty;
    a.endoDistance = meanDistance(r.endo, t.endo);
    a.epiDistance = meanDistance(r.epi, t.epi);
    if (isClosed(r.epi) || isClosed(t.epi)) {
      double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
      for (const Curve* c : {&r.epi, &t.epi, &r.endo, &t.endo})
        for (const auto& p : *c) {
          x0 = std::min(x0, p.x());
          y0 = std::min(y0, p.y());
          x1 = std::max(x1, p.x());
          y1 = std::max(y1, p.y());
        }
      const cv::Rect2d box(x0 - 2, y0 - 2, x1 - x0 + 4, y1 - y0 + 4);
      const cv::Mat A = myocardium(r, box, 8), B = myocardium(t, box, 8);
      const double inter = cv::countNonZero(A & B), total = cv::countNonZero(A) + cv::countNonZero(B);
      a.dice = total > 0 ? 2 * inter / total : 1.0;
    }
    list.push_back(a);
  }
  return list;
}

std::vector<MarkerAgreement> compareMarkers(const std::vector<MarkerPoint>& result,
                                            const std::vector<MarkerPoint>& reference, double radius,
                                            const std::string& kind)
{
  std::map<Key, std::pair<std::vector<Eigen::Vector2d>, std::vector<Eigen::Vector2d>>> groups;
  for (const auto& m : result)
    if (m.kind == kind)
      groups[{m.slice, m.frame}].first.emplace_back(m.u, m.v);
  for (const auto& m : reference)
    if (m.kind == kind)
      groups[{m.slice, m.frame}].second.emplace_back(m.u, m.v);
  std::vector<MarkerAgreement> out;
  for (const auto& [k, g] : groups) {
    MarkerAgreement a;
    a.slice = k.first;
    a.frame = k.second;
    a.result = static_cast<int>(g.first.size());
    a.reference = static_cast<int>(g.second.size());
    struct Pair {
      double d;
      std::size_t i, j;
    };
    std::vector<Pair> pairs;
    for (std::size_t i = 0; i < g.first.size(); ++i)
      for (std::size_t j = 0; j < g.second.size(); ++j) {
        const double d = (g.first[i] - g.second[j]).norm();
        if (d <= radius)
          pairs.push_back({d, i, j});
      }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.d < y.d; });
    std::vector<bool> ui(g.first.size()), uj(g.second.size());
    for (const Pair& p : pairs)
      if (!ui[p.i] && !uj[p.j]) {
        ui[p.i] = uj[p.j] = true;
        ++a.matched;
        a.errors.push_back(p.d);
      }
    out.push_back(a);
  }
  return out;
}

} // namespace tagmesh
