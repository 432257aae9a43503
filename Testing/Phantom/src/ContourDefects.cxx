#include "tagmesh/phantom/ContourDefects.h"

#include "tagmesh/landmarks/SliceContours.h"
#include "tagmesh/phantom/Random.h"
#include "tagmesh/segmentation/Error.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace tagmesh::phantom {
namespace {

/// Points every `step` mm along the polyline (closed: back to the start).
Eigen::MatrixX3d resample(const Eigen::MatrixX3d& P, double step, bool closed)
{
  const Eigen::Index n = P.rows(), segments = closed ? n : n - 1;
  std::vector<double> s{0};
  for (Eigen::Index i = 0; i < segments; ++i)
    s.push_back(s.back() + (P.row((i + 1) % n) - P.row(i)).norm());
  const int count = std::max(3, static_cast<int>(std::floor(s.back() / step)) + (closed ? 0 : 1));
  const double h = s.back() / (closed ? count : count - 1);
  Eigen::MatrixX3d out(count, 3);
  Eigen::Index seg = 0;
  for (int k = 0; k < count; ++k) {
    const double t = k * h;
    while (seg + 1 < segments && s[seg + 1] < t)
      ++seg;
    const double len = s[seg + 1] - s[seg], a = len > 0 ? std::clamp((t - s[seg]) / len, 0.0, 1.0) : 0.0;
    out.row(k) = (1 - a) * P.row(seg) + a * P.row((seg + 1) % n);
  }
  return out;
}

/// Rows of P without those in [from, from + count) (cyclic).
std::vector<Eigen::Index> withoutRun(Eigen::Index n, Eigen::Index from, Eigen::Index count)
{
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = 0; i < n; ++i)
    if ((i - from + n) % n >= count)
      keep.push_back(i);
  return keep;
}

Eigen::MatrixX3d rows(const Eigen::MatrixX3d& P, const std::vector<Eigen::Index>& idx)
{
  Eigen::MatrixX3d out(static_cast<Eigen::Index>(idx.size()), 3);
  for (std::size_t k = 0; k < idx.size(); ++k)
    out.row(static_cast<Eigen::Index>(k)) = P.row(idx[k]);
  return out;
}

/// SA epicardium as drawn by tools that take the septum from the RV: the free-wall arc from
/// one insertion to the other, a gap, the septal points, a gap. Closed loop order, starting
/// at the arc.
Eigen::MatrixX3d openEpicardium(const Eigen::MatrixX3d& P, double step, Random& rng)
{
  const Eigen::Index n = P.rows();
  const Eigen::Index septum = static_cast<Eigen::Index>(n * rng.uniform(100, 140) / 360.0);
  const Eigen::Index start = static_cast<Eigen::Index>(rng.uniform() * n);
  const Eigen::Index gapA = std::max<Eigen::Index>(1, std::lround(rng.uniform(3, 6) / step));
  const Eigen::Index gapB = std::max<Eigen::Index>(1, std::lround(rng.uniform(3, 6) / step));
  std::vector<Eigen::Index> keep;
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Index i = (start + k) % n;
    const bool inGap = k < gapA || (k >= septum && k < septum + gapB);
    if (!inGap)
      keep.push_back(i);
  }
  // Free wall first: rotate so that the points after the septum come first.
  std::rotate(keep.begin(), keep.begin() + static_cast<std::ptrdiff_t>(septum - gapA), keep.end());
  return rows(P, keep);
}

/// An open LA curve with a gap of `lo`-`hi` mm in the basal `basal` fraction of one of its
/// sides: the last rows' side when `side` is 1, the first rows' when 0, either when -1. Sets
/// `side` to the side taken.
Eigen::MatrixX3d withBasalGap(const Eigen::MatrixX3d& P, double step, double lo, double hi, Random& rng,
                              double basal = 0.4, int* side = nullptr)
{
  const Eigen::Index n = P.rows();
  const Eigen::Index len = std::max<Eigen::Index>(1, std::lround(rng.uniform(lo, hi) / step));
  const Eigen::Index room = std::max<Eigen::Index>(1, static_cast<Eigen::Index>(basal * n) - len);
  Eigen::Index from = 1 + static_cast<Eigen::Index>(rng.uniform() * room);
  const bool last = side && *side >= 0 ? *side == 1 : rng.uniform() < 0.5;
  if (side)
    *side = last ? 1 : 0;
  if (last)
    from = n - 1 - from - len;
  from = std::clamp<Eigen::Index>(from, 1, std::max<Eigen::Index>(1, n - 1 - len));
  return rows(P, withoutRun(n, from, len));
}

/// The gaps of real contours (the valve, the outflow tract, wall hidden by fat or blur):
/// epicardium 25-40 mm anywhere along one side and, half of the time, 20-30 mm in the basal
/// half of the other; endocardium, half of the time, 10-25 mm in the basal half.
Eigen::MatrixX3d withWideGaps(Eigen::MatrixX3d P, bool epi, double step, Random& rng)
{
  if (!epi)
    return rng.uniform() < 0.5 ? withBasalGap(P, step, 10, 25, rng, 0.5) : P;
  int side = -1;
  P = withBasalGap(P, step, 25, 40, rng, 0.95, &side);
  if (rng.uniform() < 0.5) {
    side = 1 - side;
    P = withBasalGap(P, step, 20, 30, rng, 0.5, &side);
  }
  return P;
}

void append(std::vector<ContourPoint>& out, const std::string& slice, int frame, const std::string& label,
            const Eigen::MatrixX3d& P)
{
  for (Eigen::Index k = 0; k < P.rows(); ++k) {
    ContourPoint p;
    p.slice = slice;
    p.frame = frame;
    p.label = label;
    p.index = static_cast<int>(k);
    p.x = P.row(k).transpose();
    out.push_back(p);
  }
}

} // namespace

DefectedContours applyContourDefects(const std::vector<ContourPoint>& truth, int frame,
                                     const std::map<std::string, SliceRole>& roles, const ContourDefectOptions& o)
{
  std::vector<SliceContours> slices = groupSliceContours(truth, frame, roles);
  Random rng(hashSeed(o.seed, 0x19));
  const double step = o.spacingPx * o.pixelMm, sigma = o.noisePx * o.pixelMm;
  // Which SA slices are dropped: any but the two ends of the stack.
  std::vector<std::size_t> sa;
  for (std::size_t i = 0; i < slices.size(); ++i) {
    if (!roles.count(slices[i].slice))
      throw Error("contour defects: slice " + slices[i].slice + " has no role");
    if (slices[i].role == SliceRole::SA)
      sa.push_back(i);
  }
  std::sort(sa.begin(), sa.end(), [&](std::size_t a, std::size_t b) {
    return slices[a].planePoint.dot(slices[sa[0]].normal) < slices[b].planePoint.dot(slices[sa[0]].normal);
  });
  DefectedContours out;
  std::vector<char> drop(slices.size(), 0);
  std::vector<std::size_t> inner(sa.size() > 2 ? sa.begin() + 1 : sa.end(), sa.size() > 2 ? sa.end() - 1 : sa.end());
  for (int k = 0; k < o.dropSlices && !inner.empty(); ++k) {
    const std::size_t pick = static_cast<std::size_t>(rng.uniform() * inner.size());
    drop[inner[pick]] = 1;
    out.dropped.push_back(slices[inner[pick]].slice);
    inner.erase(inner.begin() + static_cast<std::ptrdiff_t>(pick));
  }
  // Shifts, centred by the translation no slice can tell apart from the heart's position.
  std::vector<Eigen::Vector3d> shift(slices.size());
  std::vector<Eigen::Matrix3d> basis(slices.size());
  Eigen::Matrix3d sumP = Eigen::Matrix3d::Zero();
  Eigen::Vector3d sumS = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < slices.size(); ++i) {
    const Eigen::Vector3d n = slices[i].normal.normalized();
    const Eigen::Vector3d a = n.unitOrthogonal(), b = n.cross(a);
    basis[i] << a, b, n;
    const double r = o.maxShiftMm * rng.uniform(), th = 2 * M_PI * rng.uniform();
    shift[i] = r * (std::cos(th) * a + std::sin(th) * b);
    if (drop[i])
      continue;
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - n * n.transpose();
    sumP += P;
    sumS += shift[i];
  }
  const Eigen::Vector3d centre = -sumP.completeOrthogonalDecomposition().pseudoInverse() * sumS;
  for (std::size_t i = 0; i < slices.size(); ++i) {
    if (drop[i])
      continue;
    const SliceContours& s = slices[i];
    const Eigen::Vector3d n = basis[i].col(2);
    const Eigen::Vector3d sh = shift[i] + (centre - centre.dot(n) * n);
    out.shifts[s.slice] = sh;
    const bool closed = s.role == SliceRole::SA;
    for (const std::string label : {"endo", "epi"}) {
      const Eigen::MatrixX3d& src = label == "endo" ? s.endo : s.epi;
      if (src.rows() < 3)
        continue;
      Eigen::MatrixX3d P = resample(src, step, closed);
      for (Eigen::Index k = 0; k < P.rows(); ++k)
        P.row(k) += (sh + sigma * (rng.normal() * basis[i].col(0) + rng.normal() * basis[i].col(1))).transpose();
      if (closed && o.cyclicShift) {
        Eigen::MatrixX3d R(P.rows(), 3);
        const Eigen::Index k0 = static_cast<Eigen::Index>(rng.uniform() * P.rows());
        for (Eigen::Index k = 0; k < P.rows(); ++k)
          R.row(k) = P.row((k + k0) % P.rows());
        P = R;
      }
      if (closed && label == "epi" && o.openEpiArcs)
        P = openEpicardium(P, step, rng);
      if (!closed && o.wideLaGaps)
        P = withWideGaps(P, label == "epi", step, rng);
      else if (!closed && o.laGaps && (label == "epi" || rng.uniform() < 0.5))
        P = label == "epi" ? withBasalGap(P, step, 10, 30, rng) : withBasalGap(P, step, 5, 15, rng);
      if (!closed && o.cyclicShift) {
        if (rng.uniform() < 0.5)
          P = P.colwise().reverse().eval();
        const Eigen::Index k0 = static_cast<Eigen::Index>(rng.uniform() * P.rows());
        Eigen::MatrixX3d R(P.rows(), 3);
        for (Eigen::Index k = 0; k < P.rows(); ++k)
          R.row(k) = P.row((k + k0) % P.rows());
        P = R;
      }
      append(out.points, s.slice, frame, label, P);
    }
  }
  return out;
}

} // namespace tagmesh::phantom
