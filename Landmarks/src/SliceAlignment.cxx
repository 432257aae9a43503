#include "tagmesh/landmarks/SliceAlignment.h"

#include "tagmesh/segmentation/Error.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace tagmesh {
namespace {

struct SaLaCrossing {
  int sa = -1, la = -1;     ///< slice indices
  bool epi = false;
  Eigen::Vector3d x;        ///< where the LA curve crosses the SA plane
  Eigen::Vector3d tangent;  ///< the LA curve's unit direction there
};

double medianStep(const Eigen::MatrixX3d& P)
{
  std::vector<double> d;
  for (Eigen::Index i = 1; i < P.rows(); ++i)
    d.push_back((P.row(i) - P.row(i - 1)).norm());
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d.empty() ? 0 : d[d.size() / 2];
}

/// Where the open curve P crosses the plane (point, normal) and its direction there, skipping
/// the gaps between its pieces.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> planeCrossings(const Eigen::MatrixX3d& P, const Eigen::Vector3d& point,
                                            const Eigen::Vector3d& normal)
{
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> out;
  if (P.rows() < 2)
    return out;
  const double gap = 5 * medianStep(P);
  for (Eigen::Index i = 0; i + 1 < P.rows(); ++i) {
    const Eigen::Vector3d a = P.row(i), b = P.row(i + 1);
    const double da = (a - point).dot(normal), db = (b - point).dot(normal);
    if ((da > 0) == (db > 0) || (b - a).norm() > gap)
      continue;
    out.push_back({a + (da / (da - db)) * (b - a), (b - a).normalized()});
  }
  return out;
}

/// The closest point of the closed polyline P to x, and the unit normal of its segment
/// within the plane of normal n.
std::pair<Eigen::Vector3d, Eigen::Vector3d> closestOnLoop(const Eigen::MatrixX3d& P, const Eigen::Vector3d& x,
                                                          const Eigen::Vector3d& n)
{
  double best = 1e300;
  Eigen::Vector3d y = P.row(0), t = Eigen::Vector3d::UnitX();
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const Eigen::Vector3d a = P.row(i), b = P.row((i + 1) % P.rows());
    const Eigen::Vector3d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0 ? std::clamp((x - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const Eigen::Vector3d q = a + s * ab;
    const double d = (q - x).squaredNorm();
    if (d < best && len2 > 0) {
      best = d;
      y = q;
      t = ab.normalized();
    }
  }
  return {y, n.cross(t).normalized()};
}

Eigen::Matrix<double, 3, 2> planeBasis(const Eigen::Vector3d& n)
{
  Eigen::Matrix<double, 3, 2> A;
  const Eigen::Vector3d a = n.normalized().unitOrthogonal();
  A << a, n.normalized().cross(a);
  return A;
}

std::vector<SaLaCrossing> crossings(const std::vector<SliceContours>& s)
{
  std::vector<SaLaCrossing> out;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = 0; j < s.size(); ++j) {
      if (s[i].role != SliceRole::SA || s[j].role != SliceRole::LA)
        continue;
      for (bool epi : {false, true}) {
        const Eigen::MatrixX3d& la = epi ? s[j].epi : s[j].endo;
        const Eigen::MatrixX3d& sa = epi ? s[i].epi : s[i].endo;
        if (sa.rows() < 3 || la.rows() < 2)
          continue;
        for (const auto& [x, t] : planeCrossings(la, s[i].planePoint, s[i].normal.normalized()))
          out.push_back({static_cast<int>(i), static_cast<int>(j), epi, x, t});
      }
    }
  return out;
}

} // namespace

SliceAlignment estimateSliceShifts(const std::vector<SliceContours>& slices, const SliceAlignmentOptions& o)
{
  if (o.rounds < 0 || !(o.maxCrossingMm > 0) || !(o.huberMm > 0) || !(o.ridge > 0))
    throw Error("slice alignment: rounds must not be negative, distances and ridge must be positive");
  const int n = static_cast<int>(slices.size());
  std::vector<Eigen::Matrix<double, 3, 2>> basis;
  for (const SliceContours& s : slices)
    basis.push_back(planeBasis(s.normal));
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * n);
  SliceAlignment out;
  for (const SliceContours& s : slices)
    out.shifts.push_back({s.slice, Eigen::Vector3d::Zero(), 0});
  auto residuals = [&](std::vector<SliceContours>& moved, Eigen::MatrixXd* J, Eigen::VectorXd* r, Eigen::VectorXd* w,
                       std::vector<int>* count) {
    const std::vector<SaLaCrossing> cs = crossings(moved);
    if (J) {
      J->setZero(static_cast<Eigen::Index>(cs.size()), 2 * n);
      r->setZero(static_cast<Eigen::Index>(cs.size()));
      w->setZero(static_cast<Eigen::Index>(cs.size()));
    }
    double sum = 0;
    int used = 0;
    for (std::size_t k = 0; k < cs.size(); ++k) {
      const SaLaCrossing& c = cs[k];
      const SliceContours& sa = moved[c.sa];
      const Eigen::Vector3d ni = sa.normal.normalized();
      const auto [y, nc] = closestOnLoop(c.epi ? sa.epi : sa.endo, c.x, ni);
      const double d = nc.dot(c.x - y);
      if (std::abs(d) > o.maxCrossingMm || std::abs(c.tangent.dot(ni)) < o.minCrossingSine)
        continue;
      sum += d * d;
      ++used;
      if (count) {
        ++(*count)[c.sa];
        ++(*count)[c.la];
      }
      if (!J)
        continue;
      // An SA shift moves the contour. An LA shift d moves the crossing by d and then along
      // the curve back into the SA plane: d - (d.n / t.n) t. A curve nearly in the SA plane
      // (the apex) says too little to be used.
      const double tn = c.tangent.dot(ni);
      const Eigen::Index row = static_cast<Eigen::Index>(k);
      const Eigen::Matrix3d move = Eigen::Matrix3d::Identity() - c.tangent * ni.transpose() / tn;
      J->block<1, 2>(row, 2 * c.la) = nc.transpose() * move * basis[c.la];
      J->block<1, 2>(row, 2 * c.sa) = -nc.transpose() * basis[c.sa];
      (*r)(row) = -d;
      (*w)(row) = std::abs(d) > o.huberMm ? o.huberMm / std::abs(d) : 1.0;
    }
    out.crossings = used;
    return used ? std::sqrt(sum / used) : 0.0;
  };
  auto apply = [&](const Eigen::VectorXd& v) {
    for (int i = 0; i < n; ++i)
      out.shifts[i].shift = basis[i] * v.segment<2>(2 * i);
    return shiftSlices(slices, out);
  };
  std::vector<SliceContours> moved = slices;
  std::vector<int> count(n, 0);
  out.rmsBefore = residuals(moved, nullptr, nullptr, nullptr, &count);
  // The heart's position itself is not seen: a common translation t (each slice's share of
  // it, P_i t, in its plane) changes the crossings only at second order. The shifts of the
  // slices the crossings see are relative to their mean position: they add up to zero (G u
  // = 0, held by a penalty). A slice no crossing sees stays where it is (held by the same
  // penalty): in the sum it took up the others' drift (a basal slice above the LA curves'
  // ends moved 1.4 mm, and 3.4 mm once an apical cap joined the stack).
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(3, 2 * n);
  Eigen::VectorXd unseen = Eigen::VectorXd::Zero(2 * n);
  for (int i = 0; i < n; ++i)
    if (count[i] > 0)
      G.middleCols<2>(2 * i) = basis[i];
    else
      unseen.segment<2>(2 * i).setOnes();
  constexpr double kGauge = 100.0;
  if (out.crossings == 0) {
    out.skipped = "no long-axis contour crosses a short-axis slice";
    return out;
  }
  // One LA view sees each SA slice's shift along one line only, and nothing tells a wrong
  // LA contour from shifted SA slices: the robustness sweep's one-view studies came out
  // worse corrected (fit 0.61 -> 1.14 mm median from segmented contours, 20 of 22 worse).
  int views = 0;
  for (int i = 0; i < n; ++i)
    views += slices[i].role == SliceRole::LA && count[i] > 0;
  if (views < o.minLongAxisViews) {
    out.skipped = std::to_string(views) + " long-axis view crosses the short-axis slices; the correction needs " +
                  std::to_string(o.minLongAxisViews);
    out.rmsAfter = out.rmsBefore;
    return out;
  }
  for (int round = 0; round < o.rounds; ++round) {
    Eigen::MatrixXd J;
    Eigen::VectorXd r, w;
    residuals(moved, &J, &r, &w, nullptr);
    const Eigen::MatrixXd JtW = J.transpose() * w.asDiagonal();
    const Eigen::MatrixXd H = JtW * J + o.ridge * Eigen::MatrixXd::Identity(2 * n, 2 * n) +
                              kGauge * (G.transpose() * G + Eigen::MatrixXd(unseen.asDiagonal()));
    const Eigen::VectorXd step =
        H.ldlt().solve(JtW * r - o.ridge * u - kGauge * (G.transpose() * (G * u) + unseen.cwiseProduct(u)));
    u += step;
    moved = apply(u);
    if (step.cwiseAbs().maxCoeff() < 1e-3)
      break;
  }
  std::fill(count.begin(), count.end(), 0);
  out.rmsAfter = residuals(moved, nullptr, nullptr, nullptr, &count);
  for (int i = 0; i < n; ++i)
    out.shifts[i].crossings = count[i];
  return out;
}

std::vector<SliceContours> shiftSlices(const std::vector<SliceContours>& slices, const SliceAlignment& a)
{
  std::vector<SliceContours> out = slices;
  for (SliceContours& s : out)
    for (const SliceShift& sh : a.shifts)
      if (sh.slice == s.slice) {
        s.planePoint += sh.shift;
        for (Eigen::MatrixX3d* c : {&s.endo, &s.epi})
          if (c->rows())
            *c = c->rowwise() + sh.shift.transpose();
      }
  return out;
}

} // namespace tagmesh
