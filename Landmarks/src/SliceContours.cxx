#include "tagmesh/landmarks/SliceContours.h"

#include "tagmesh/landmarks/ContourGaps.h"
#include "tagmesh/segmentation/Error.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <set>

namespace tagmesh {
namespace {

struct Polyline {
  Eigen::MatrixX3d P;
  Eigen::VectorXd weight;
};

Polyline toPolyline(std::vector<const ContourPoint*> pts, const std::string& what)
{
  std::sort(pts.begin(), pts.end(), [](const ContourPoint* a, const ContourPoint* b) { return a->index < b->index; });
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (pts[i]->index == pts[i - 1]->index)
      throw Error(what + ": index " + std::to_string(pts[i]->index) + " appears twice");
  if (pts.size() < 3)
    throw Error(what + ": a contour needs at least 3 points, found " + std::to_string(pts.size()));
  Polyline out{Eigen::MatrixX3d(pts.size(), 3), Eigen::VectorXd(pts.size())};
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!pts[i]->x.allFinite())
      throw Error(what + ": point " + std::to_string(pts[i]->index) + " has non-finite coordinates");
    out.P.row(i) = pts[i]->x.transpose();
    out.weight[i] = pts[i]->weight;
  }
  if ((out.weight.array() == 1).all())
    out.weight.resize(0);
  return out;
}

// Its ends lie farther apart than a gap (the rule of contours drawn as pieces).
bool isOpenCurve(const Eigen::MatrixX3d& P)
{
  return P.rows() >= 3 && (P.row(P.rows() - 1) - P.row(0)).norm() > gapThreshold(P);
}

// An open curve whose rows start anywhere along it (tables whose rows were shifted
// cyclically): the row to start from so that its widest step, the opening at the base, falls
// between its last point and its first.
Eigen::Index widestStepEnd(const Eigen::MatrixX3d& P)
{
  const Eigen::Index n = P.rows();
  if (n < 3)
    return 0;
  Eigen::Index widest = n - 1; // the step from row n-1 back to row 0
  double best = (P.row(0) - P.row(n - 1)).norm();
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    const double d = (P.row(i + 1) - P.row(i)).norm();
    if (d > best) {
      best = d;
      widest = i;
    }
  }
  return (widest + 1) % n;
}

template <typename M>
M rotatedRows(const M& P, Eigen::Index first)
{
  if (first == 0 || P.rows() == 0)
    return P;
  M out(P.rows(), P.cols());
  for (Eigen::Index k = 0; k < P.rows(); ++k)
    out.row(k) = P.row((first + k) % P.rows());
  return out;
}

Eigen::MatrixX3d openAtWidestStep(const Eigen::MatrixX3d& P)
{
  return rotatedRows(P, widestStepEnd(P));
}

} // namespace

std::vector<SliceContours> groupSliceContours(const std::vector<ContourPoint>& points, int frame,
                                              const std::map<std::string, SliceRole>& roles)
{
  std::vector<std::string> order;
  std::map<std::string, std::map<std::string, std::vector<const ContourPoint*>>> bySlice;
  for (const ContourPoint& p : points) {
    if (p.frame != frame)
      continue;
    if (p.label != "endo" && p.label != "epi")
      throw Error("contours: slice " + p.slice + " has label '" + p.label + "' (expected endo or epi)");
    if (!bySlice.count(p.slice))
      order.push_back(p.slice);
    bySlice[p.slice][p.label].push_back(&p);
  }
  if (order.empty())
    throw Error("contours: no contour at frame " + std::to_string(frame));
  std::vector<SliceContours> out;
  for (const std::string& name : order) {
    SliceContours s;
    s.slice = name;
    auto& labels = bySlice[name];
    if (labels.count("endo")) {
      Polyline c = toPolyline(labels["endo"], "contours: slice " + name + " endo");
      s.endo = std::move(c.P);
      s.endoWeight = std::move(c.weight);
    }
    if (labels.count("epi")) {
      Polyline c = toPolyline(labels["epi"], "contours: slice " + name + " epi");
      s.epi = std::move(c.P);
      s.epiWeight = std::move(c.weight);
    }
    Eigen::MatrixX3d all(s.endo.rows() + s.epi.rows(), 3);
    all << s.endo, s.epi;
    s.planePoint = all.colwise().mean().transpose();
    const Eigen::MatrixX3d d = all.rowwise() - s.planePoint.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(d.transpose() * d);
    s.normal = eig.eigenvectors().col(0);
    const double off = (d * s.normal).cwiseAbs().maxCoeff();
    if (off > 1.0)
      throw Error("contours: the points of slice " + name + " do not lie in one plane (" + std::to_string(off) +
                  " mm off)");
    out.push_back(s);
  }
  // Roles: given, else the largest group of parallel planes is short-axis.
  std::size_t best = 0, bestCount = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::size_t c = 0;
    for (const auto& t : out)
      c += std::abs(out[i].normal.dot(t.normal)) > std::cos(20.0 * M_PI / 180.0);
    if (c > bestCount) {
      best = i;
      bestCount = c;
    }
  }
  // When all planes are parallel, geometry cannot tell: a slice whose endocardium is an open
  // curve (a U from base to base) is long-axis.
  const bool oneGroup = bestCount == out.size();
  for (auto& s : out) {
    const auto it = roles.find(s.slice);
    const bool parallel = std::abs(s.normal.dot(out[best].normal)) > std::cos(20.0 * M_PI / 180.0);
    s.role = it != roles.end() ? it->second
                               : (parallel && !(oneGroup && isOpenCurve(openAtWidestStep(s.endo))) ? SliceRole::SA : SliceRole::LA);
    if (s.role == SliceRole::LA)
      for (auto [c, w] : {std::pair{&s.endo, &s.endoWeight}, std::pair{&s.epi, &s.epiWeight}}) {
        const Eigen::Index first = widestStepEnd(*c);
        *c = rotatedRows(*c, first);
        *w = rotatedRows(*w, first);
      }
  }
  return out;
}

bool hasLongAxis(const std::vector<SliceContours>& slices)
{
  return std::any_of(slices.begin(), slices.end(), [](const SliceContours& s) { return s.role == SliceRole::LA; });
}

} // namespace tagmesh
