#include "SliceFit.h"

#include "tagmesh/deformation/MeshMeasures.h"
#include "tagmesh/deformation/SurfaceDistance.h"
#include "tagmesh/deformation/ThinPlateSpline.h"
#include "tagmesh/landmarks/ApicalRings.h"
#include "tagmesh/landmarks/ContradictingLandmarks.h"

#include <chrono>
#include <map>

namespace tagmesh::app {
namespace {

/// The image landmarks at both ends of every long-axis contour: the base ends.
Eigen::MatrixX3d longAxisBaseEnds(const LandmarkSet& lm)
{
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> range; // (slice, label) -> first, last index
  for (const LandmarkPair& p : lm.pairs)
    if ((p.label == "LA/endo" || p.label == "LA/epi") && p.index >= 0) {
      auto it = range.emplace(std::make_pair(p.slice, p.label), std::make_pair(p.index, p.index)).first;
      it->second.first = std::min(it->second.first, p.index);
      it->second.second = std::max(it->second.second, p.index);
    }
  std::vector<Eigen::Vector3d> ends;
  for (const LandmarkPair& p : lm.pairs) {
    const auto it = range.find({p.slice, p.label});
    if (it != range.end() && (p.index == it->second.first || p.index == it->second.second))
      ends.push_back(p.image);
  }
  Eigen::MatrixX3d E(static_cast<Eigen::Index>(ends.size()), 3);
  for (std::size_t i = 0; i < ends.size(); ++i)
    E.row(static_cast<Eigen::Index>(i)) = ends[i].transpose();
  return E;
}

/// Pairs that contradict a nearer one (SA and LA samples where the contours cross) are left
/// out of the fit and of TPS; returns their list.
nlohmann::json leaveOutContradictions(LandmarkSet& lm, double edge)
{
  const std::vector<Contradiction> bad = contradictingLandmarks(lm.pairs, edge);
  std::vector<char> drop(lm.pairs.size(), 0);
  nlohmann::json list = nlohmann::json::array();
  for (const Contradiction& c : bad) {
    drop[c.dropped] = 1;
    const LandmarkPair &d = lm.pairs[c.dropped], &k = lm.pairs[c.kept];
    list.push_back({{"id", d.id}, {"label", d.label}, {"slice", d.slice}, {"index", d.index}, {"contradicts_id", k.id},
                    {"model_distance_mm", c.modelDistance}, {"image_distance_mm", c.imageDistance}});
  }
  std::vector<LandmarkPair> kept;
  for (std::size_t i = 0; i < lm.pairs.size(); ++i)
    if (!drop[i])
      kept.push_back(lm.pairs[i]);
  lm.pairs = std::move(kept);
  return list;
}

} // namespace

std::vector<PlaneContours> toPlaneContours(const std::vector<SliceContours>& slices)
{
  std::vector<PlaneContours> out;
  for (const SliceContours& s : slices) {
    PlaneContours p;
    p.slice = s.slice;
    p.plane.point = s.planePoint;
    p.plane.normal = s.normal;
    p.endo = s.endo;
    p.epi = s.epi;
    p.closed = s.closed();
    out.push_back(std::move(p));
  }
  return out;
}

SliceFit fitSlices(const std::vector<SliceContours>& slices, const PreparedModel& prepared, const FitRequest& r)
{
  // One or two planes cannot place a ventricle in 3D: along the axis and round it the fit
  // would be the model's guess (one SA slice alone was fitted 12.9 mm from the truth).
  if (slices.size() < 3) {
    std::string names;
    for (const SliceContours& s : slices)
      names += (names.empty() ? "" : ", ") + s.slice;
    throw Error("fit: " + std::to_string(slices.size()) + " slice" + (slices.size() == 1 ? "" : "s") +
                " with contours (" + names + "); a fit needs at least 3 (short- or long-axis) to place the LV in 3D");
  }
  const auto t = std::chrono::steady_clock::now();
  const TriangleMesh& model = prepared.model;
  SliceFit out;
  out.landmarks = pairLandmarks(slices, model.V, model.F, r.landmarks);
  out.leftOut = leaveOutContradictions(out.landmarks, meanEdgeLength(model));
  out.embedded = embedLandmarks(out.landmarks.pairs, model, "landmarks", 1e-6);
  out.secondsLandmarks = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  const LVFrame& frame = out.landmarks.imageFrame;
  if (r.baseLimit && r.valvePoints.size() >= 3) {
    Eigen::MatrixX3d valve(static_cast<Eigen::Index>(r.valvePoints.size()), 3);
    for (std::size_t k = 0; k < r.valvePoints.size(); ++k)
      valve.row(static_cast<Eigen::Index>(k)) = r.valvePoints[k].transpose();
    out.base = basePlaneThrough(valve, frame.axis, out.embedded.image);
  } else if (r.baseLimit) {
    const Eigen::MatrixX3d ends = longAxisBaseEnds(out.landmarks);
    if (ends.rows() >= 3)
      out.base = basePlaneThrough(ends, frame.axis, out.embedded.image);
  }
  out.planeContours = toPlaneContours(slices);
  // Contour attraction pulls towards the slices' contours and, beyond the last SA slice, the
  // apical rings through the LA curves (estimates: trusted to within their tolerance).
  // Attraction leaves the LA epicardial tips out: they lie beyond the apex, as the LA apex
  // landmarks do.
  std::vector<PlaneContours> attract = withoutEpicardialTips(out.planeContours, frame.axis, r.epiTipCut);
  if (r.apicalRings)
    for (PlaneContours& ring : toPlaneContours(apicalRings(slices, frame, r.rings))) {
      ring.tolerance = r.ringTolerance;
      attract.push_back(std::move(ring));
      ++out.rings;
    }
  SurfaceFitOptions o = r.fit;
  o.landmarkWeights = out.embedded.weight;
  out.checked = fitSurfaceFoldFree(prepared, out.embedded.model, out.embedded.image, o, out.base, attract);
  return out;
}

TriangleMesh tpsBaseline(const SliceFit& f, const TriangleMesh& model, const TriangleMesh& input)
{
  const std::vector<SurfacePoint> onInput = embedOnSurface(surfacePointPositions(f.embedded.model, model), input);
  return thinPlateSplineWarp(input, surfacePointPositions(onInput, input), f.embedded.image);
}

} // namespace tagmesh::app
