#include "tagmesh/landmarks/LandmarkPairing.h"

#include "tagmesh/landmarks/CorrespondingSamples.h"
#include "tagmesh/landmarks/PieceSamples.h"
#include "tagmesh/landmarks/PlaneCut.h"
#include "tagmesh/landmarks/StackPlacement.h"
#include "tagmesh/segmentation/Error.h"

#include <algorithm>
#include <cmath>

namespace tagmesh {
namespace {

Eigen::Vector3d mapDirection(const Eigen::Vector3d& d, const LVFrame& from, const LVFrame& to)
{
  return (d.dot(from.reference) * to.reference + d.dot(from.side()) * to.side() + d.dot(from.axis) * to.axis).normalized();
}

// A piece of a cut: segments [first, first + count) of `c` (indices modulo its size).
CutPolyline piece(const CutPolyline& c, int first, int count)
{
  CutPolyline out;
  out.closed = false;
  const int n = static_cast<int>(c.points.rows());
  out.points.resize(count + 1, 3);
  for (int k = 0; k <= count; ++k)
    out.points.row(k) = c.points.row((first + k) % n);
  for (int k = 0; k < count; ++k) {
    const int s = (first + k) % static_cast<int>(c.triangles.size());
    out.triangles.push_back(c.triangles[s]);
    out.segmentStart.push_back(c.segmentStart[s]);
    out.segmentEnd.push_back(c.segmentEnd[s]);
  }
  return out;
}

struct ModelSample {
  Eigen::Vector3d x;
  int triangle;
  Eigen::Vector3d bary;
};

// The point weight of a contour at `q` (1 without weights).
double weightAt(const Eigen::VectorXd& w, const ArcPosition& q)
{
  if (w.size() == 0)
    return 1.0;
  const Eigen::Index a = q.segment % w.size(), b = (q.segment + 1) % w.size();
  return (1 - q.t) * w[a] + q.t * w[b];
}

ModelSample modelSample(const CutPolyline& c, const ArcPosition& q)
{
  const Eigen::Vector3d b = (1 - q.t) * c.segmentStart[q.segment] + q.t * c.segmentEnd[q.segment];
  return {pointAt(c.points, q), c.triangles[q.segment], b};
}

// A given apex point (e.g. a guide-point file's APEX_POINT) paired with the model's vertex
// nearest its frame's apex.
LandmarkPair apexPair(const Eigen::Vector3d& image, const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                      const LVFrame& model, long id)
{
  Eigen::Index v = 0;
  (V.rowwise() - model.apex().transpose()).rowwise().squaredNorm().minCoeff(&v);
  LandmarkPair p;
  p.id = id;
  p.label = "apex";
  p.slice = "APEX_POINT";
  p.index = 0;
  p.image = image;
  p.model = V.row(v).transpose();
  for (Eigen::Index f = 0; f < F.rows() && p.triangle < 0; ++f)
    for (int j = 0; j < 3; ++j)
      if (F(f, j) == v) {
        p.triangle = static_cast<int>(f);
        p.u = j == 1 ? 1.0 : 0.0;
        p.v = j == 2 ? 1.0 : 0.0;
      }
  return p;
}

} // namespace

LandmarkSet pairLandmarks(const std::vector<SliceContours>& slices, const Eigen::MatrixX3d& V,
                          const Eigen::MatrixX3i& F, const LandmarkOptions& o)
{
  if (o.shortAxisPoints < 3 || o.longAxisPoints < 2)
    throw Error("landmarks: need at least 3 points per short-axis contour and 2 per long-axis contour");
  LandmarkSet out;
  out.imageFrame = imageLVFrame(slices, o.imageReference);
  out.modelFrame = modelLVFrame(V, F, o.modelReference);
  // Only LA contours place the base; without them the model's radius profile places the stack.
  const bool longAxis = hasLongAxis(slices);
  if (!longAxis && out.imageFrame.lengthKnown) {
    out.stackPlacement = placeShortAxisStack(slices, out.imageFrame, V, F, out.modelFrame, o.baseInset);
    if (out.stackPlacement) {
      out.imageFrame.base += out.stackPlacement->baseDepth * out.imageFrame.axis;
      out.imageFrame.length = out.stackPlacement->length;
    }
  }
  const LVFrame& im = out.imageFrame;
  const LVFrame& mo = out.modelFrame;
  // Image lengths map to model lengths by the base-apex ratio (isotropic, as the global step).
  const double scale = im.lengthKnown && im.length > 0 ? mo.length / im.length : 1.0;
  // Base triangles (flat, facing along the axis near the base level) split long-axis cuts.
  auto isBase = [&](int f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double level = ((a + b + c) / 3.0 - mo.base).dot(mo.axis);
    return n.norm() > 0 && std::abs(n.normalized().dot(mo.axis)) > std::cos(30.0 * M_PI / 180.0) &&
           level > -0.1 * mo.length;
  };

  long id = 1;
  auto add = [&](const SliceContours& s, const std::string& label, int index, const Eigen::Vector3d& image,
                 const ModelSample& m, double weight) {
    LandmarkPair p;
    p.id = id++;
    p.label = std::string(s.role == SliceRole::SA ? "SA/" : "LA/") + label;
    p.slice = s.slice;
    p.index = index;
    p.image = image;
    p.model = m.x;
    p.triangle = m.triangle;
    p.u = m.bary[1];
    p.v = m.bary[2];
    p.weight = weight;
    out.pairs.push_back(p);
  };

  for (const SliceContours& s : slices) {
    PlaneCorrespondence pc;
    pc.slice = s.slice;
    pc.role = s.role;
    pc.imageNormal = s.normal;
    pc.modelNormal = mapDirection(s.normal, im, mo);
    // The plane's anchor: where it meets the axis (SA), else its point nearest the base point.
    const double an = im.axis.dot(s.normal);
    if (s.role == SliceRole::SA && std::abs(an) > 0.3)
      pc.imagePoint = im.base + ((s.planePoint - im.base).dot(s.normal) / an) * im.axis;
    else
      pc.imagePoint = im.base + ((s.planePoint - im.base).dot(s.normal)) * s.normal;
    Eigen::Vector3d local = im.local(pc.imagePoint);
    if (!im.lengthKnown) // one slice, no long axis: mid-ventricular
      local.z() = -0.5 * mo.length / scale;
    pc.relativePosition = im.length > 0 ? -local.z() / im.length : 0.5;
    if (s.role == SliceRole::SA && longAxis && im.length > 0 && pc.relativePosition < o.baseInset) {
      local.z() = -o.baseInset * im.length;
      pc.movedInsideBase = true;
    }
    pc.modelPoint = mo.fromLocal(scale * local);
    out.planes.push_back(pc);

    const double modelPosition = pc.movedInsideBase ? o.baseInset : pc.relativePosition;
    const std::string where = "landmarks: slice " + s.slice + " (model plane at " +
                              std::to_string(static_cast<int>(std::lround(100 * modelPosition))) +
                              " % from base to apex)";
    const std::vector<CutPolyline> cuts = cutByPlane(V, F, pc.modelPoint, pc.modelNormal);
    if (cuts.empty())
      throw Error(where + ": the plane misses the model");

    if (s.role == SliceRole::SA) {
      std::vector<const CutPolyline*> loops;
      for (const auto& c : cuts)
        if (c.closed && c.points.rows() >= 3)
          loops.push_back(&c);
      std::sort(loops.begin(), loops.end(), [&](const CutPolyline* a, const CutPolyline* b) {
        return enclosedArea(a->points, pc.modelNormal) > enclosedArea(b->points, pc.modelNormal);
      });
      const bool hasEndo = s.endo.rows() >= 3, hasEpi = s.epi.rows() >= 3;
      // A slice moved inside the base from above it: the long-axis contours' ends put the base
      // below a slice that shows the LV, which says more about them than about the model.
      const std::string above =
          pc.movedInsideBase ? "; the slice lies " + std::to_string(std::lround(-100 * pc.relativePosition)) +
                                   " % of the LV's length above the base the long-axis contours' ends give: check "
                                   "their basal ends"
                             : "";
      if (loops.empty())
        throw Error(where + ": the model's cut there has no closed contour" + above);
      if (hasEndo && loops.size() < 2)
        throw Error(where + ": the model's cut there has no cavity, the image has an endocardium" + above);
      const CutPolyline* modelEpi = loops[0];
      const CutPolyline* modelEndo = loops.size() >= 2 ? loops[1] : nullptr;
      const Eigen::Vector3d imageCentre = loopCentroid(hasEndo ? s.endo : s.epi);
      const Eigen::Vector3d modelCentre = loopCentroid(hasEndo ? modelEndo->points : modelEpi->points);
      for (int pass = 0; pass < 2; ++pass) {
        const bool endo = pass == 0;
        if ((endo && !hasEndo) || (!endo && !hasEpi))
          continue;
        const Eigen::MatrixX3d& P = endo ? s.endo : s.epi;
        const CutPolyline& M = endo ? *modelEndo : *modelEpi;
        std::vector<ArcPosition> qi, qm;
        try {
          qi = closedContourSamples(P, im, imageCentre, o.shortAxisPoints);
        } catch (const Error& e) {
          throw Error(where + " " + (endo ? "endo" : "epi") + ": " + e.what() +
                      " (a long-axis slice taken for short-axis? name the roles with --mapping)");
        }
        qm = closedContourSamples(M.points, mo, modelCentre, o.shortAxisPoints);
        const Eigen::VectorXd& w = endo ? s.endoWeight : s.epiWeight;
        for (int k = 0; k < o.shortAxisPoints; ++k)
          add(s, endo ? "endo" : "epi", k, pointAt(P, qi[k]), modelSample(M, qm[k]), weightAt(w, qi[k]));
      }
      continue;
    }

    // Long axis: the cut's loop without its base segments gives the open endo and epi curves.
    std::vector<CutPolyline> curves;
    for (const auto& c : cuts) {
      const int n = static_cast<int>(c.triangles.size());
      std::vector<char> base(n);
      for (int k = 0; k < n; ++k)
        base[k] = isBase(c.triangles[k]);
      int first = 0;
      while (first < n && !base[first])
        ++first;
      if (first == n) {
        if (!c.closed)
          curves.push_back(c);
        continue;
      }
      for (int k = 1; k <= n; ++k) { // runs of non-base segments, cyclically after a base one
        const int s0 = (first + k) % n;
        if (base[s0])
          continue;
        int len = 0;
        while (len < n && !base[(s0 + len) % n])
          ++len;
        curves.push_back(piece(c, s0, len));
        k += len;
      }
    }
    std::sort(curves.begin(), curves.end(), [](const CutPolyline& a, const CutPolyline& b) {
      return polylineLength(a.points, false) > polylineLength(b.points, false);
    });
    if (curves.size() > 2)
      curves.resize(2);
    const bool hasEndo = s.endo.rows() >= 2, hasEpi = s.epi.rows() >= 2;
    if (curves.size() < static_cast<std::size_t>(hasEndo) + hasEpi)
      throw Error(where + ": the model's cut there does not give an endocardial and an epicardial curve");
    // The epicardium lies farther from the axis.
    auto axisDistance = [&](const CutPolyline& c) {
      double d = 0;
      for (Eigen::Index i = 0; i < c.points.rows(); ++i) {
        const Eigen::Vector3d l = mo.local(c.points.row(i).transpose());
        d += std::hypot(l.x(), l.y());
      }
      return d / c.points.rows();
    };
    if (curves.size() == 2 && axisDistance(curves[0]) < axisDistance(curves[1]))
      std::swap(curves[0], curves[1]);
    for (int pass = 0; pass < 2; ++pass) {
      const bool endo = pass == 0;
      if ((endo && !hasEndo) || (!endo && !hasEpi))
        continue;
      const Eigen::MatrixX3d& P = endo ? s.endo : s.epi;
      const CutPolyline& M = endo && curves.size() == 2 ? curves[1] : curves[0];
      const PairedSamples q = openPairedSamples(P, im, s.normal, M.points, mo, pc.modelNormal, o.longAxisPoints);
      const Eigen::VectorXd& w = endo ? s.endoWeight : s.epiWeight;
      for (std::size_t k = 0; k < q.image.size(); ++k)
        add(s, endo ? "endo" : "epi", static_cast<int>(k), pointAt(P, q.image[k]), modelSample(M, q.model[k]),
            weightAt(w, q.image[k]) * (q.atGap[k] ? o.gapEndWeight : 1.0));
      if (!endo && o.apex) {
        const auto ti = apexOfOpenContour(P, im), tm = apexOfOpenContour(M.points, mo);
        if (ti && tm)
          add(s, "apex", 0, pointAt(P, *ti), modelSample(M, *tm), weightAt(s.epiWeight, *ti));
      }
    }
  }
  if (o.apexPoint)
    out.pairs.push_back(apexPair(*o.apexPoint, V, F, mo, id));
  return out;
}

} // namespace tagmesh
