#include "tagmesh/landmarks/LVFrame.h"

#include "tagmesh/landmarks/PlaneCut.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/LVAxis.h"
#include "tagmesh/segmentation/Median.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace tagmesh {
namespace {

// Principal axes of the points (columns, increasing variance) and their mean.
Eigen::Matrix3d principalAxes(const std::vector<Eigen::Vector3d>& pts, Eigen::Vector3d& mean)
{
  mean.setZero();
  for (const auto& p : pts)
    mean += p / static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts)
    cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  return eig.eigenvectors();
}

// Direction of the best-fit line through the points (largest principal axis).
Eigen::Vector3d principalDirection(const std::vector<Eigen::Vector3d>& pts, Eigen::Vector3d& mean)
{
  return principalAxes(pts, mean).col(2);
}

// The usual orientation of the LV in patient LPS: apex anterior, inferior and to the left,
// so apex -> base points right, posterior and superior.
const Eigen::Vector3d kAnatomicalApexToBase = -anatomicalApexDirection();

} // namespace

Eigen::Vector3d LVFrame::local(const Eigen::Vector3d& x) const
{
  const Eigen::Vector3d d = x - base;
  return {d.dot(reference), d.dot(side()), d.dot(axis)};
}

Eigen::Vector3d LVFrame::fromLocal(const Eigen::Vector3d& c) const
{
  return base + c.x() * reference + c.y() * side() + c.z() * axis;
}

Eigen::Vector3d perpendicularReference(const Eigen::Vector3d& axis, const Eigen::Vector3d& hint)
{
  for (const Eigen::Vector3d& h : {hint, Eigen::Vector3d(Eigen::Vector3d::UnitX()), Eigen::Vector3d(Eigen::Vector3d::UnitY())}) {
    const Eigen::Vector3d r = h - h.dot(axis) * axis;
    if (h.norm() > 0 && r.norm() > 0.1 * h.norm())
      return r.normalized();
  }
  return axis.unitOrthogonal();
}

LVFrame imageLVFrame(const std::vector<SliceContours>& slices, const std::optional<Eigen::Vector3d>& reference)
{
  std::vector<Eigen::Vector3d> centres;
  std::vector<double> areas;
  std::vector<const SliceContours*> sa, la;
  for (const SliceContours& s : slices) {
    if (s.role == SliceRole::LA) {
      la.push_back(&s);
      continue;
    }
    sa.push_back(&s);
    const Eigen::MatrixX3d& c = s.endo.rows() >= 3 ? s.endo : s.epi;
    centres.push_back(loopCentroid(c));
    areas.push_back(enclosedArea(c, s.normal));
  }
  if (sa.empty()) {
    std::string names;
    for (const SliceContours* s : la)
      names += (names.empty() ? "" : ", ") + s->slice;
    throw Error("contours: no short-axis slice, so no LV axis (long-axis: " + names + ")");
  }
  LVFrame f;
  Eigen::Vector3d mean;
  Eigen::Vector3d axis = principalDirection(centres, mean);
  double spread = 0;
  for (const auto& c : centres)
    spread = std::max(spread, std::abs((c - mean).dot(axis)));
  if (centres.size() < 2 || spread < 1.0) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (const SliceContours* s : sa)
      n += s->normal.dot(sa[0]->normal) >= 0 ? s->normal : Eigen::Vector3d(-s->normal);
    axis = n.normalized();
  }
  // Apex -> base: long-axis curves end at the base and reach the apex in between.
  std::vector<double> ends, tips;
  for (const SliceContours* s : la)
    for (const Eigen::MatrixX3d* c : {&s->endo, &s->epi}) {
      if (c->rows() < 3)
        continue;
      ends.push_back((c->row(0).transpose() - mean).dot(axis));
      ends.push_back((c->row(c->rows() - 1).transpose() - mean).dot(axis));
      if (c == &s->epi || s->epi.rows() < 3) {
        const Eigen::VectorXd proj = (c->rowwise() - mean.transpose()) * axis;
        const double endLevel = 0.5 * (ends[ends.size() - 1] + ends[ends.size() - 2]);
        // The tip is the point farthest from the ends' level.
        const double lo = proj.minCoeff(), hi = proj.maxCoeff();
        tips.push_back(std::abs(lo - endLevel) > std::abs(hi - endLevel) ? lo : hi);
      }
    }
  // Without LA curves anatomy decides whenever the axis runs within 60 degrees of the usual
  // apex direction (as the segmentation's LV axis does): a stack covering the basal half
  // has its largest cavity mid-stack, and the area cue turned such studies upside down.
  double sign = 1;
  if (!tips.empty())
    sign = median(ends) > median(tips) ? 1 : -1;
  else if (centres.size() >= 3 && std::abs(axis.dot(kAnatomicalApexToBase)) < 0.5) {
    double corr = 0;
    for (std::size_t i = 0; i < centres.size(); ++i)
      corr += (centres[i] - mean).dot(axis) * (areas[i] - median(areas));
    sign = corr >= 0 ? 1 : -1; // the cavity widens towards the base
  } else
    sign = axis.dot(kAnatomicalApexToBase) >= 0 ? 1 : -1;
  axis *= sign;
  for (double& x : ends)
    x *= sign;
  for (double& x : tips)
    x *= sign;
  f.axis = axis;

  std::vector<double> levels;
  for (const SliceContours* s : sa)
    levels.push_back((s->planePoint - mean).dot(axis));
  std::sort(levels.begin(), levels.end());
  double baseLevel = levels.back(), apexLevel = levels.front();
  if (!tips.empty()) {
    baseLevel = median(ends);
    apexLevel = *std::min_element(tips.begin(), tips.end());
    f.lengthKnown = true;
  } else if (levels.size() >= 2) {
    std::vector<double> gaps;
    for (std::size_t i = 1; i < levels.size(); ++i)
      gaps.push_back(levels[i] - levels[i - 1]);
    apexLevel -= median(gaps);
    f.lengthKnown = true;
  }
  f.base = mean + baseLevel * axis;
  f.length = baseLevel - apexLevel;
  f.reference = perpendicularReference(axis, reference.value_or(Eigen::Vector3d::UnitX()));
  return f;
}

namespace {

// Cuts of the mesh perpendicular to `axis` at 10 %, 20 %, ... 90 % of its extent: how many
// show a cavity (a second loop of at least 5 % of the outer one's area), the correlation of
// level with cavity area, and the cavity centres.
struct AxisProbe {
  int cavityCuts = 0;
  double areaTrend = 0;
  std::vector<Eigen::Vector3d> centres;
};

AxisProbe probeAxis(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::Vector3d& point,
                    const Eigen::Vector3d& axis)
{
  const Eigen::VectorXd proj = (V.rowwise() - point.transpose()) * axis;
  const double lo = proj.minCoeff(), hi = proj.maxCoeff();
  AxisProbe p;
  std::vector<double> levels, areas;
  for (int k = 1; k <= 9; ++k) {
    const double level = lo + 0.1 * k * (hi - lo);
    std::vector<std::pair<double, const CutPolyline*>> loops;
    const auto cuts = cutByPlane(V, F, point + level * axis, axis);
    for (const auto& c : cuts)
      if (c.closed && c.points.rows() >= 3)
        loops.emplace_back(enclosedArea(c.points, axis), &c);
    std::sort(loops.begin(), loops.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    if (loops.size() >= 2 && loops[1].first > 0.05 * loops[0].first) {
      ++p.cavityCuts;
      levels.push_back(level);
      areas.push_back(loops[1].first);
      p.centres.push_back(loopCentroid(loops[1].second->points));
    }
  }
  if (levels.size() >= 2) {
    double ml = 0, ma = 0;
    for (std::size_t i = 0; i < levels.size(); ++i) {
      ml += levels[i] / levels.size();
      ma += areas[i] / areas.size();
    }
    for (std::size_t i = 0; i < levels.size(); ++i)
      p.areaTrend += (levels[i] - ml) * (areas[i] - ma);
  }
  return p;
}

} // namespace

LVFrame modelLVFrame(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const std::optional<Eigen::Vector3d>& reference)
{
  if (V.rows() < 4 || F.rows() < 4 || !V.allFinite())
    throw Error("model: the mesh is empty or has non-finite coordinates");
  // Candidate axes: the principal axes of the vertices. The long axis is the one along which
  // cuts show the cavity at most levels (a thick cup cut across its axis gives two loops).
  std::vector<Eigen::Vector3d> pts;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    pts.push_back(V.row(i).transpose());
  Eigen::Vector3d mean;
  const Eigen::Matrix3d axes = principalAxes(pts, mean);
  Eigen::Vector3d axis = axes.col(2);
  AxisProbe best = probeAxis(V, F, mean, axis);
  for (int k = 1; k >= 0; --k) {
    const AxisProbe p = probeAxis(V, F, mean, axes.col(k));
    if (p.cavityCuts > best.cavityCuts) {
      best = p;
      axis = axes.col(k);
    }
  }
  if (best.cavityCuts < 3)
    throw Error("model: no long axis found (cuts across the mesh show no cavity); the model must be a closed "
                "myocardial surface, endocardium and epicardium joined at the base");
  // The cavity widens towards the base.
  if (best.areaTrend < 0)
    axis = -axis;
  // Refine through the cavity centres.
  Eigen::Vector3d linePoint = mean;
  for (int iter = 0; iter < 2; ++iter) {
    const AxisProbe p = probeAxis(V, F, linePoint, axis);
    if (p.centres.size() < 3)
      break;
    Eigen::Vector3d c;
    Eigen::Vector3d refined = principalDirection(p.centres, c);
    if (refined.dot(axis) < 0)
      refined = -refined;
    if (refined.dot(axis) < std::cos(30.0 * M_PI / 180.0))
      break; // cavity too irregular to trust
    axis = refined;
    linePoint = c;
  }
  // The base: the highest level whose cut still shows the cavity (a slanted or ragged base
  // rim lies above it), by bisection up from the highest probe that does.
  const Eigen::VectorXd proj = (V.rowwise() - linePoint.transpose()) * axis;
  const double lo = proj.minCoeff(), hi = proj.maxCoeff();
  auto showsCavity = [&](double level) {
    std::vector<double> areas;
    for (const auto& c : cutByPlane(V, F, linePoint + level * axis, axis))
      if (c.closed && c.points.rows() >= 3)
        areas.push_back(enclosedArea(c.points, axis));
    std::sort(areas.rbegin(), areas.rend());
    return areas.size() >= 2 && areas[1] > 0.05 * areas[0];
  };
  double below = lo, above = hi;
  for (int k = 9; k >= 1; --k)
    if (showsCavity(lo + 0.1 * k * (hi - lo))) {
      below = lo + 0.1 * k * (hi - lo);
      break;
    }
  for (int it = 0; it < 20 && above - below > 1e-3 * (hi - lo); ++it) {
    const double mid = 0.5 * (below + above);
    (showsCavity(mid) ? below : above) = mid;
  }
  LVFrame f;
  f.axis = axis;
  f.base = linePoint + below * axis;
  f.length = below - lo;
  f.lengthKnown = true;
  f.reference = perpendicularReference(axis, reference.value_or(Eigen::Vector3d::UnitX()));
  return f;
}

} // namespace tagmesh
