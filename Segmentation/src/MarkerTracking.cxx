#include "tagmesh/segmentation/MarkerTracking.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace tagmesh {

namespace {

// Tag-line coordinate of p: integer on the lines (line 0 through `reference`).
double tagLineCoordinate(const TagFamily& f, const Eigen::Vector2d& reference, const Eigen::Vector2d& p)
{
  double ku, kv;
  waveVector(f, ku, kv);
  return ku * (p.x() - reference.x()) + kv * (p.y() - reference.y());
}

} // namespace

int tagLineIndex(const TagFamily& f, const Eigen::Vector2d& reference, const Eigen::Vector2d& p)
{
  return static_cast<int>(std::lround(tagLineCoordinate(f, reference, p)));
}

std::vector<TrackedMarker> numberedGridMarkers(const std::vector<Eigen::Vector2d>& crossings, const TagFamily& a,
                                               const TagFamily& b, const Eigen::Vector2d& reference, std::size_t slice)
{
  std::vector<std::pair<int, int>> lines; // each crossing's (i, j)
  std::map<std::pair<int, int>, std::pair<double, std::size_t>> best; // (i, j) -> (off lattice, crossing)
  for (std::size_t k = 0; k < crossings.size(); ++k) {
    const double u = tagLineCoordinate(a, reference, crossings[k]), v = tagLineCoordinate(b, reference, crossings[k]);
    lines.emplace_back(static_cast<int>(std::lround(u)), static_cast<int>(std::lround(v)));
    const double off = std::hypot(u - lines.back().first, v - lines.back().second);
    const auto it = best.find(lines.back());
    if (it == best.end() || off < it->second.first)
      best[lines.back()] = {off, k};
  }
  std::vector<TrackedMarker> out;
  for (std::size_t k = 0; k < crossings.size(); ++k) { // in the crossings' order
    if (best.at(lines[k]).second != k)
      continue;
    TrackedMarker m;
    m.kind = "grid";
    m.i = lines[k].first;
    m.j = lines[k].second;
    m.id = gridMarkerId(slice, m.i, m.j);
    m.p = m.start = crossings[k];
    out.push_back(m);
  }
  return out;
}

void trackGridMarkers(std::vector<TrackedMarker>& markers, const TagFamilyResponse& a, const TagFamilyResponse& b,
                      const Contour2D& endo, const Contour2D& epi, double maxMove)
{
  std::vector<Eigen::Vector2d> next(markers.size());
  for (std::size_t m = 0; m < markers.size(); ++m) {
    TrackedMarker& k = markers[m];
    if (!k.alive || k.kind != "grid")
      continue;
    const Eigen::Vector2d predicted = k.p + k.velocity;
    Eigen::Vector2d p = predicted;
    const bool conv = refineTagCrossing(a, b, p);
    if (!conv || (p - predicted).norm() > maxMove) {
      k.alive = false;
      continue;
    }
    k.visible = insideMyocardium(endo, epi, p);
    next[m] = p;
  }
  // Two markers on one crossing: the one that moved less keeps it.
  for (std::size_t m = 0; m < markers.size(); ++m)
    for (std::size_t n = m + 1; n < markers.size(); ++n) {
      TrackedMarker &x = markers[m], &y = markers[n];
      if (x.alive && y.alive && x.kind == "grid" && y.kind == "grid" && (next[m] - next[n]).norm() < 0.5) {
        const bool xStays = (next[m] - x.p).norm() <= (next[n] - y.p).norm();
        (xStays ? y : x).alive = false;
      }
    }
  for (std::size_t m = 0; m < markers.size(); ++m)
    if (markers[m].alive && markers[m].kind == "grid") {
      markers[m].velocity = next[m] - markers[m].p;
      markers[m].p = next[m];
    }
}

namespace {

// Where marker k should be now: its start moved as its live neighbours (k itself aside) moved
// since theirs.
Eigen::Vector2d predictFromNeighbours(const std::vector<TrackedMarker>& markers, const TrackedMarker& k, double spacing)
{
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();
  double weight = 0;
  int count = 0;
  for (const TrackedMarker& n : markers) {
    if (!n.alive || n.kind != "grid" || &n == &k)
      continue;
    const double d = (n.start - k.start).norm();
    if (d > 2.5 * spacing)
      continue;
    const double w = std::exp(-0.5 * d * d / (spacing * spacing));
    shift += w * (n.p - n.start);
    weight += w;
    ++count;
  }
  return count >= 2 ? Eigen::Vector2d(k.start + shift / weight) : k.p;
}

// Whether p is grid marker k's own crossing as counted from its nearest visible live
// neighbours (up to three within 2.5 spacings): the tag lines of each family crossed from a
// neighbour to p must be the difference of their line indices. The majority decides (a
// neighbour may have slipped itself); with no such neighbour nothing says otherwise.
bool linesCountedAgree(const std::vector<TrackedMarker>& markers, const TrackedMarker& k, const Eigen::Vector2d& p,
                       const TagFamilyResponse& a, const TagFamilyResponse& b, double spacing)
{
  std::vector<std::pair<double, const TrackedMarker*>> near;
  for (const TrackedMarker& n : markers)
    if (n.alive && n.visible && n.kind == "grid" && &n != &k && (n.p - p).norm() <= 2.5 * spacing)
      near.emplace_back((n.p - p).norm(), &n);
  std::sort(near.begin(), near.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  int agree = 0, disagree = 0;
  for (std::size_t m = 0; m < std::min<std::size_t>(3, near.size()); ++m) {
    const TrackedMarker& n = *near[m].second;
    const bool same = std::lround(tagLinesCrossed(a, n.p, p)) == k.i - n.i &&
                      std::lround(tagLinesCrossed(b, n.p, p)) == k.j - n.j;
    ++(same ? agree : disagree);
  }
  return agree >= disagree;
}

} // namespace

void dropIncoherentMarkers(std::vector<TrackedMarker>& markers, double spacing, double maxDeviation)
{
  std::vector<std::size_t> off;
  for (std::size_t m = 0; m < markers.size(); ++m) {
    const TrackedMarker& k = markers[m];
    if (k.alive && k.kind == "grid" && (predictFromNeighbours(markers, k, spacing) - k.p).norm() > maxDeviation)
      off.push_back(m);
  }
  for (std::size_t m : off) // decided on the same neighbours for all
    markers[m].alive = false;
}

void recoverGridMarkers(std::vector<TrackedMarker>& markers, const TagFamilyResponse& a, const TagFamilyResponse& b,
                        const Contour2D& endo, const Contour2D& epi, double spacing, double maxMove)
{
  std::vector<std::size_t> back;
  std::vector<Eigen::Vector2d> where;
  for (std::size_t m = 0; m < markers.size(); ++m) {
    const TrackedMarker& k = markers[m];
    if (k.alive || k.kind != "grid")
      continue;
    const Eigen::Vector2d predicted = predictFromNeighbours(markers, k, spacing);
    Eigen::Vector2d p = predicted;
    if (!refineTagCrossing(a, b, p) || (p - predicted).norm() > maxMove || !insideMyocardium(endo, epi, p))
      continue;
    const auto held = [&](const Eigen::Vector2d& q) { return (q - p).norm() < 0.5 * spacing; };
    bool taken = std::any_of(where.begin(), where.end(), held);
    for (const TrackedMarker& n : markers)
      taken = taken || (n.alive && n.kind == "grid" && held(n.p));
    if (taken || !linesCountedAgree(markers, k, p, a, b, spacing)) // the phase count last: it samples the most
      continue;
    back.push_back(m);
    where.push_back(p);
  }
  for (std::size_t k = 0; k < back.size(); ++k) {
    TrackedMarker& m = markers[back[k]];
    m.alive = m.visible = true;
    m.velocity.setZero();
    m.p = where[k];
  }
}

void trackContourMarkers(std::vector<TrackedMarker>& markers, const std::vector<ContourTagPoint>& crossings,
                         const std::string& kind, int family, double maxMove)
{
  std::vector<int> owner(crossings.size(), -1);
  std::vector<double> dist(crossings.size(), 1e300);
  for (std::size_t m = 0; m < markers.size(); ++m) {
    TrackedMarker& k = markers[m];
    if (!k.alive || k.kind != kind || k.family != family)
      continue;
    int best = -1;
    double bestD = maxMove;
    for (std::size_t c = 0; c < crossings.size(); ++c) {
      const double d = (crossings[c].p - k.p).norm();
      if (d <= bestD) {
        bestD = d;
        best = static_cast<int>(c);
      }
    }
    if (best < 0) {
      k.alive = false;
      continue;
    }
    if (owner[best] >= 0) { // shared: the nearer marker keeps it
      if (bestD >= dist[best]) {
        k.alive = false;
        continue;
      }
      markers[owner[best]].alive = false;
    }
    owner[best] = static_cast<int>(m);
    dist[best] = bestD;
  }
  for (std::size_t c = 0; c < crossings.size(); ++c)
    if (owner[c] >= 0)
      markers[owner[c]].p = crossings[c].p;
}

} // namespace tagmesh
