#include "tagmesh/segmentation/SegmentStudy.h"

#include "tagmesh/segmentation/ApicalCap.h"
#include "tagmesh/segmentation/CarriedContour.h"
#include "tagmesh/segmentation/ConcaveEnvelope.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/FloatImage.h"
#include "tagmesh/segmentation/HalfPastTheBase.h"
#include "tagmesh/segmentation/LVAxis.h"
#include "tagmesh/segmentation/LVCentre.h"
#include "tagmesh/segmentation/LongAxisBoundary.h"
#include "tagmesh/segmentation/MarkerTracking.h"
#include "tagmesh/segmentation/MitralAnnulus.h"
#include "tagmesh/segmentation/Median.h"
#include "tagmesh/segmentation/TagLattice.h"
#include "tagmesh/segmentation/TagSuppression.h"
#include "tagmesh/segmentation/WallConfinement.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <utility>

namespace tagmesh {
namespace {

void appendContour(std::vector<ContourPoint>& out, const StudyImage& s, int frame, const char* label, const Contour2D& c)
{
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    ContourPoint p;
    p.slice = s.name;
    p.frame = frame;
    p.label = label;
    p.index = static_cast<int>(i);
    p.u = c.points[i].x();
    p.v = c.points[i].y();
    p.x = s.image.geometry.toPatient(p.u, p.v);
    out.push_back(p);
  }
}

// Median distance (mm) between the epicardium and the endocardium along their shared rays.
double wallThicknessMm(const ShortAxisBoundary& b, double pixelMm)
{
  std::vector<double> t;
  if (b.endo.points.size() == b.epi.points.size())
    for (std::size_t k = 0; k < b.endo.points.size(); ++k)
      t.push_back((b.epi.points[k] - b.endo.points[k]).norm() * pixelMm);
  return median(t);
}

// Frames in the order they are segmented: end-diastole first, then on through the cycle.
std::vector<int> frameOrder(int ed, int n)
{
  std::vector<int> order;
  for (int k = 0; k < n; ++k)
    order.push_back((ed + k) % n);
  return order;
}

// A point at `pixel` (pixels and mm off the plane) lies off the slice: farther from its plane
// than half its thickness (at least half a pixel).
bool offSlicePlane(const SliceGeometry& g, const Eigen::Vector3d& pixel)
{
  return std::abs(pixel.z()) > 0.5 * std::max(g.thickness, g.columnSpacing) + 1e-6;
}

// A user's contours of one slice, per frame drawn (pixels of the slice): each is kept as
// drawn at its frame, and the frames between are propagated from them.
std::map<int, ShortAxisBoundary> givenBoundaries(const std::vector<ContourPoint>& given, const StudyImage& slice)
{
  const SliceGeometry& g = slice.image.geometry;
  const int frames = static_cast<int>(slice.image.frames.size());
  std::map<int, ShortAxisBoundary> out;
  for (const ContourPoint& p : given) {
    if (p.slice != slice.name)
      continue;
    if (p.frame < 0 || p.frame >= frames)
      throw Error("initial contours: " + slice.name + " has no frame " + std::to_string(p.frame) + " (it has " +
                  std::to_string(frames) + ")");
    const Eigen::Vector3d q = g.toPixel(p.x);
    if (!std::isfinite(q.x()) || offSlicePlane(g, q) || q.x() < 0 ||
        q.y() < 0 || q.x() > g.columns - 1 || q.y() > g.rows - 1)
      throw Error("initial contours: point " + std::to_string(p.index) + " of " + slice.name + " " + p.label +
                  " lies outside the slice (off the image or its plane)");
    ShortAxisBoundary& b = out[p.frame];
    if (p.label == "endo")
      b.endo.points.push_back(q.head<2>());
    else if (p.label == "epi")
      b.epi.points.push_back(q.head<2>());
    else
      throw Error("initial contours: label '" + p.label + "' of " + slice.name + " is neither endo nor epi");
  }
  for (auto& [frame, b] : out) {
    // An apical slice without a cavity has its epicardium drawn alone.
    if (b.epi.points.size() < 3 || (!b.endo.points.empty() && b.endo.points.size() < 3))
      throw Error("initial contours: " + slice.name + " frame " + std::to_string(frame) +
                  " needs an epi contour of at least 3 points, and an endo contour of at least 3 or none");
    b.centre = contourCentroid(b.endo.points.empty() ? b.epi : b.endo);
  }
  return out;
}

// The frame of `given` nearest frame `ed` around the cycle (the drawn frame nearest
// end-diastole, the cap nearest a frame without one); -1 when `given` is empty.
int nearestFrame(const std::map<int, ShortAxisBoundary>& given, int ed, int frames)
{
  int best = -1, bestDistance = frames;
  for (const auto& entry : given) {
    const int d = std::min((entry.first - ed + frames) % frames, (ed - entry.first + frames) % frames);
    if (d < bestDistance) {
      best = entry.first;
      bestDistance = d;
    }
  }
  return best;
}

// Blood-pool candidates of a slice at end-diastole, then, when tagged, those of two frames
// later: at end-diastole the blood is tagged like the wall, and the de-tagged LV and RV pools
// can merge into one blob between them; two frames on, the blood's tags have washed out.
// End-diastole's come first, so they are taken where they lie on the LV axis.
std::vector<BloodPoolCandidate> poolCandidates(const std::vector<FloatImage>& detagged,
                                               const SliceSegmentationReport& slice, int ed, double pixelMm)
{
  std::vector<BloodPoolCandidate> c = bloodPoolCandidates(detagged[ed], pixelMm);
  const int frames = static_cast<int>(detagged.size());
  if (slice.families.empty() || frames < 3)
    return c;
  const std::vector<BloodPoolCandidate> later = bloodPoolCandidates(detagged[(ed + 2) % frames], pixelMm);
  c.insert(c.end(), later.begin(), later.end());
  return c;
}

const char* const kNoSeed = "no blood pool found to seed the LV (pass --seed to give the LV centre)";
const char* const kAboveBase = "no myocardium (above the base)";
const char* const kBeyondApex = "no LV blood pool (beyond the apex, or another structure)";

// A slice between two that show the LV at this frame is neither above the base nor beyond
// the apex, however dark its wall or pool looks (a small heart's papillary muscles, coil
// bias): those reasons are cleared. `order`: the slices along the stack.
void keepBetweenLVSlices(std::vector<const char*>& reasons, const std::vector<std::size_t>& order)
{
  std::vector<std::size_t> showing; // positions along the stack of the slices that show the LV
  for (std::size_t k = 0; k < order.size(); ++k)
    if (!reasons[order[k]])
      showing.push_back(k);
  if (showing.size() < 2)
    return;
  for (std::size_t k = showing.front() + 1; k < showing.back(); ++k)
    if (reasons[order[k]] == kAboveBase || reasons[order[k]] == kBeyondApex)
      reasons[order[k]] = nullptr;
}

// A run of frames a slice is left out above the base takes in the frames next to it whose
// wall is more than half way down to the run's darkest (HalfPastTheBase.h): the wall change
// rule's fixed 0.8 kept the frame beside the run on about a quarter of the runs' ends, the
// slab more than half past the base there (four sweeps: 49 such frames out, 9 lost).
void takeInFramesHalfPastTheBase(const std::vector<std::vector<double>>& darkening,
                                 const std::vector<std::map<int, ShortAxisBoundary>>& given, double darkest,
                                 const std::vector<std::size_t>& stackOrder,
                                 std::vector<std::vector<const char*>>& reasonsAt, std::vector<std::vector<bool>>& dimAt)
{
  const int frames = static_cast<int>(reasonsAt.size());
  for (std::size_t i = 0; i < darkening.size(); ++i) {
    std::vector<bool> leftOut(frames), open(frames);
    for (int f = 0; f < frames; ++f) {
      leftOut[f] = reasonsAt[f][i] == kAboveBase;
      open[f] = !reasonsAt[f][i] && !given[i].count(f);
    }
    for (int f : halfPastTheBase(darkening[i], leftOut, open, darkest)) {
      reasonsAt[f][i] = kAboveBase;
      dimAt[f][i] = true;
      keepBetweenLVSlices(reasonsAt[f], stackOrder);
    }
  }
}

// What an apical cap on SA slice i at frame f is judged against (ApicalCap.h): its
// neighbour towards the base j (the next slice showing the LV there), which a slice h beyond
// j (or none: h == j) narrows to the expected radius; and where to search from, j's centre.
// None when the stack does not narrow towards i or its narrowing ends before i (past the apex).
struct CapPrior {
  CapNeighbour neighbour;
  Eigen::Vector2d from;
};

std::optional<CapPrior> capPrior(std::size_t i, std::size_t j, std::size_t h, int f,
                                 const std::vector<SliceGeometry>& geometry,
                                 const std::vector<std::vector<ShortAxisBoundary>>& bounds)
{
  const ShortAxisBoundary& n = bounds[j][f];
  if (n.endo.empty() || n.epi.empty())
    return std::nullopt;
  CapPrior p{capNeighbour(n, geometry[j].pixelMm()), {}};
  const double d23 = std::abs((geometry[i].center() - geometry[j].center()).dot(geometry[j].normal()));
  double r1 = 0, d12 = 0;
  if (h != j) {
    const ShortAxisBoundary& inner = bounds[h][f];
    if (!inner.endo.empty() && contourArea(inner.endo) < contourArea(n.endo))
      return std::nullopt; // the stack widens this way: the base
    r1 = capNeighbour(inner, geometry[h].pixelMm()).epiRadiusMm;
    d12 = std::abs((geometry[j].center() - geometry[h].center()).dot(geometry[j].normal()));
  }
  p.neighbour.expectedRadiusMm = capRadiusMm(r1, p.neighbour.epiRadiusMm, d12, d23);
  const Eigen::Vector2d c = contourCentroid(n.epi);
  p.from = geometry[i].toPixel(geometry[j].toPatient(c.x(), c.y())).head<2>();
  return p;
}

// A slice's boundary search: on a tagged slice the epicardium's edges on their own scale, and
// the endocardium's half-level bias not modelled (the model draws no tags).
ShortAxisBoundaryOptions forSlice(ShortAxisBoundaryOptions o, bool tagged)
{
  o.halfLevelBias = o.halfLevelBias && !tagged;
  o.epicardialEdgeScale = o.epicardialEdgeScale || tagged;
  return o;
}

// SA slices left out as beyond the apex (or above the base) next to the apical end of the run
// of slices that show the LV at a frame (its cavity the smaller end's): apical caps where they
// show one at most frames of the cycle, counting those it shows the cavity's tip in (the apex
// barely moves; a slice past it showed a "cap" at 3 of 12 frames; an untagged apical slice
// showed the tip at 10 of 18 and a cap at the other 8, and kept none). Frames the stack's
// narrowing put past the apex (a neighbour's epicardium found short) are searched again with
// the nearest cap's radius and centre. Those frames' boundaries become the caps, their
// reasons are cleared and their tags followed.
void keepApicalCaps(const std::vector<std::size_t>& order, const std::vector<SliceGeometry>& geometry,
                    const std::vector<std::size_t>& sa, const std::vector<std::vector<FloatImage>>& detagged,
                    const std::vector<bool>& tagged, const ShortAxisBoundaryOptions& bo, const ApicalCapOptions& co,
                    std::vector<std::vector<ShortAxisBoundary>>& bounds,
                    std::vector<std::vector<const char*>>& reasons, std::vector<std::vector<bool>>& dim)
{
  const int frames = static_cast<int>(reasons.size());
  std::map<std::size_t, std::map<int, ShortAxisBoundary>> caps; // by slice, by frame
  std::map<std::size_t, std::map<int, CapNeighbour>> missed;    // frames without a prior
  auto search = [&](std::size_t i, int f, const CapPrior& p) {
    std::optional<ShortAxisBoundary> cap =
        apicalCap(detagged[sa[i]][f], p.from, geometry[i].pixelMm(), p.neighbour, forSlice(bo, tagged[i]), co);
    if (cap)
      caps[i][f] = std::move(*cap);
  };
  for (int f = 0; f < frames; ++f) {
    std::vector<std::size_t> showing; // positions along the stack
    for (std::size_t k = 0; k < order.size(); ++k)
      if (!reasons[f][order[k]])
        showing.push_back(k);
    if (showing.empty())
      continue;
    const std::size_t a = order[showing.front()], b = order[showing.back()];
    const bool towardsEnd = showing.size() < 2 || bounds[a][f].endo.empty() || bounds[b][f].endo.empty() ||
                            contourArea(bounds[b][f].endo) < contourArea(bounds[a][f].endo);
    for (int end = 0; end < 2; ++end) {
      if (showing.size() >= 2 && (end == 1) != towardsEnd)
        continue; // the base's end
      const std::size_t last = end ? showing.back() : showing.front();
      const long k = static_cast<long>(last) + (end ? 1 : -1);
      if (k < 0 || k >= static_cast<long>(order.size()))
        continue;
      const std::size_t i = order[k], j = order[last];
      if (reasons[f][i] != kBeyondApex && reasons[f][i] != kAboveBase)
        continue;
      const std::size_t h = showing.size() < 2 ? j : order[end ? showing[showing.size() - 2] : showing[1]];
      const std::optional<CapPrior> p = capPrior(i, j, h, f, geometry, bounds);
      if (p && p->neighbour.expectedRadiusMm > 0)
        search(i, f, *p);
      else if (p)
        missed[i][f] = p->neighbour;
    }
  }
  for (auto& [i, byFrame] : caps) {
    // The frames it shows a cavity in count: the cavity's tip passes through the slice.
    const std::size_t slice = i; // a structured binding cannot be captured (C++17)
    const auto showing = std::count_if(reasons.begin(), reasons.end(), [&](const auto& r) { return !r[slice]; });
    if (byFrame.size() + showing < co.minFrameFraction * frames)
      continue;
    for (const auto& [f, neighbour] : missed[i]) {
      const ShortAxisBoundary& near = byFrame.at(nearestFrame(byFrame, f, frames));
      CapPrior p{neighbour, contourCentroid(near.epi)};
      p.neighbour.expectedRadiusMm = capNeighbour(near, geometry[i].pixelMm()).epiRadiusMm;
      search(i, f, p);
    }
    for (auto& [f, cap] : byFrame) {
      bounds[i][f] = std::move(cap);
      reasons[f][i] = nullptr;
      dim[f][i] = false;
    }
  }
}

// value(i, f) of each SA slice frame over the median of the values of the slices with a
// centre at that frame. Empty with fewer than three such slices.
std::vector<std::vector<double>> againstTheStudy(std::size_t slices, int frames,
                                                 const std::vector<std::optional<Eigen::Vector2d>>& centres,
                                                 const std::function<double(std::size_t, int)>& value)
{
  if (std::count_if(centres.begin(), centres.end(), [](const auto& c) { return c.has_value(); }) < 3)
    return {};
  std::vector<std::vector<double>> out(slices, std::vector<double>(frames, 1.0));
  for (int f = 0; f < frames; ++f) {
    std::vector<double> values;
    for (std::size_t i = 0; i < slices; ++i)
      if (centres[i])
        values.push_back(out[i][f] = value(i, f));
    const double typical = std::max(1e-9, median(values));
    for (std::size_t i = 0; i < slices; ++i)
      out[i][f] = centres[i] ? out[i][f] / typical : 1.0;
  }
  return out;
}

// SA slice frames that the long-axis views' annulus lies more than half a slice thickness
// beyond are above the base: they are not kept (not between two LV slices, not drawn by
// the user). On 24 systolic frames of a basal slice over AV-groove fat the annulus
// lay 6-15 mm beyond the plane, and 0-9 mm short of it where the slice showed the LV. Only
// when the long-axis curves reach above every SA slice kept at end-diastole (by a quarter
// thickness): curves that stop short of the base (a small heart's thick systolic wall ended
// them 8 mm short at end-diastole, 21 mm at end-systole) would take good frames out.
void leaveOutAboveAnnulus(const Study& study, const std::vector<std::size_t>& sa, int ed,
                          const std::vector<std::size_t>& stackOrder,
                          const std::vector<std::map<int, ShortAxisBoundary>>& given,
                          const std::vector<AnnulusFrame>& annulus,
                          const std::vector<std::vector<bool>>& confirmed, std::vector<std::vector<bool>>& keep,
                          StudySegmentation& out)
{
  const int frames = static_cast<int>(annulus.size());
  std::vector<std::vector<double>> depth;
  for (std::size_t i : sa)
    depth.push_back(annulusDepthBelowPlane(study.slices[i].image.geometry, annulus));
  for (std::size_t i = 0; i < sa.size(); ++i)
    if (keep[i][ed] && !(depth[i][ed] <= -0.25 * study.slices[sa[i]].image.geometry.thickness))
      return;
  for (int f = 0; f < frames; ++f) {
    std::vector<const char*> reasons(sa.size(), nullptr);
    for (std::size_t i = 0; i < sa.size(); ++i)
      if (!keep[i][f])
        reasons[i] = kNoSeed; // any reason: not a slice that shows the LV
      else if (!given[i].count(f) && depth[i][f] > 0.5 * study.slices[sa[i]].image.geometry.thickness &&
               (confirmed.empty() || confirmed[i][f]))
        reasons[i] = kAboveBase;
    keepBetweenLVSlices(reasons, stackOrder);
    for (std::size_t i = 0; i < sa.size(); ++i)
      if (keep[i][f] && reasons[i] == kAboveBase) {
        keep[i][f] = false;
        ++out.slices[sa[i]].leftOut[kAboveBase];
      }
  }
}

// A frame's tag modulation and its families' Gabor responses, where the markers are sought.
struct Filtered {
  FloatImage modulation;
  std::vector<TagFamilyResponse> responses;
};

// The end-diastolic endocardium replaced by the next frame's, carried back by the affine map
// of the grid markers seen in both (none with fewer than six).
void carryEndocardiumBack(const std::vector<TrackedMarker>& tracked, const std::map<long, Eigen::Vector2d>& atEd,
                          const Contour2D& next, Contour2D& endDiastolic)
{
  if (next.empty() || endDiastolic.empty())
    return;
  std::vector<Eigen::Vector2d> from, to;
  for (const TrackedMarker& m : tracked)
    if (const auto at = atEd.find(m.id); at != atEd.end() && m.kind == "grid" && m.alive && m.visible) {
      from.push_back(at->second);
      to.push_back(m.p);
    }
  if (const auto map = pairedAffineMap(from, to))
    endDiastolic = mappedBack(next, *map);
}

// With fewer than three SA slices to compare, a wall darker than this fraction of the trend
// its level follows from end-diastole has passed the base. Tag fading only brightens tissue,
// ever more slowly: the trend is the least concave envelope of the levels, which bridges the
// frames above the base (the brightest since end-diastole alone, it kept the frames on the
// way back, whose wall had brightened with the fading but not yet to the myocardium's).
// After the long-axis views, which take their LV axis from these frames.
void leaveOutDarkenedWalls(const std::vector<std::vector<ShortAxisBoundary>>& bounds, const std::vector<std::size_t>& sa,
                           int ed, const std::vector<std::map<int, ShortAxisBoundary>>& given, double ratio,
                           std::vector<std::vector<bool>>& keep, StudySegmentation& out)
{
  for (std::size_t i = 0; i < sa.size(); ++i) {
    const int frames = static_cast<int>(bounds[i].size());
    std::vector<int> kept;
    std::vector<double> since, level;
    for (int k = 0; k < frames; ++k) {
      const int f = (ed + k) % frames;
      if (keep[i][f]) {
        kept.push_back(f);
        since.push_back(k);
        level.push_back(bounds[i][f].wallLevel);
      }
    }
    const std::vector<double> trend = concaveEnvelope(since, level);
    for (std::size_t k = 0; k < kept.size(); ++k)
      if (!given[i].count(kept[k]) && level[k] < ratio * trend[k]) {
        keep[i][kept[k]] = false;
        ++out.slices[sa[i]].leftOut[kAboveBase];
      }
  }
}

// " (SA01: reason; ...)": why each slice was left out, for the one-line error.
std::string leftOutSummary(const std::vector<SliceSegmentationReport>& slices)
{
  std::string s;
  for (const auto& r : slices)
    if (!r.leftOut.empty())
      s += (s.empty() ? " (" : "; ") + r.name + ": " + r.leftOut.begin()->first;
  return s.empty() ? s : s + ")";
}

} // namespace

std::vector<TagFamily> prescribedTagFamilies(const StudyImage& s)
{
  std::vector<TagFamily> out;
  if (!(s.tagSpacingMm > 0))
    return out;
  for (double a : s.tagAnglesDeg)
    out.push_back({s.tagSpacingMm / s.image.geometry.pixelMm(), a});
  return out;
}

StudySegmentation segmentStudy(const Study& study, const SegmentationOptions& o,
                               const std::function<void(double, const std::string&)>& progress)
{
  StudySegmentation out;
  const int frames = study.frameCount();
  if (frames < 1)
    throw Error(study.source.string() + ": the study has no frames");
  if (o.markers && frames < 2)
    throw Error(study.source.string() + ": one image per slice; tracking markers needs a cine (at least 2 frames), "
                                        "or segment the contours alone with --no-markers");
  out.endDiastolicFrame = study.endDiastolicFrame;
  out.endSystolicFrame = study.endSystolicFrame();
  const std::size_t S = study.slices.size();
  std::vector<std::vector<FloatImage>> detagged(S);
  double work = 0;
  const double totalWork = (o.markers ? 3.0 : 2.0) * S * frames;
  auto step = [&](const std::string& what) {
    work += 1;
    if (progress)
      progress(work / totalWork, what);
  };

  // Tag families and de-tagged frames.
  for (std::size_t s = 0; s < S; ++s) {
    const StudyImage& sl = study.slices[s];
    SliceSegmentationReport rep;
    rep.name = sl.name;
    rep.role = sl.role;
    rep.families = prescribedTagFamilies(sl);
    if (rep.families.empty()) {
      const TagSpectrumEstimate est = estimateTagFamilies(frameImage(sl.image, study.endDiastolicFrame), o.spectrum);
      rep.families = est.families;
      rep.peakRatios = est.peakRatios;
      rep.familiesEstimated = true;
    }
    for (int f = 0; f < frames; ++f) {
      detagged[s].push_back(suppressTags(frameImage(sl.image, f), rep.families, o.notchWidth));
      step(sl.name + " tags");
    }
    out.slices.push_back(rep);
  }

  // LV centres on the short-axis slices at end-diastole.
  std::vector<std::size_t> sa;
  std::vector<std::vector<BloodPoolCandidate>> candidates;
  std::vector<SliceGeometry> geometry;
  std::vector<std::string> names;
  std::vector<std::map<int, ShortAxisBoundary>> given; // per SA slice: the user's contours by frame
  std::vector<int> start;                               // per SA slice: its first segmented frame
  auto hasSlice = [&](const std::string& name, SliceRole role) {
    return std::any_of(study.slices.begin(), study.slices.end(),
                       [&](const StudyImage& sl) { return sl.name == name && sl.role == role; });
  };
  for (const ContourPoint& p : o.initialContours)
    if (!hasSlice(p.slice, SliceRole::SA) && !hasSlice(p.slice, SliceRole::LA))
      throw Error("initial contours: the study has no short- or long-axis slice named '" + p.slice + "'");
  for (const SlicePoint& p : o.points)
    if (!hasSlice(p.slice, SliceRole::SA))
      throw Error("points: the study has no short-axis slice named '" + p.slice + "'");
  for (std::size_t s = 0; s < S; ++s)
    if (study.slices[s].role == SliceRole::SA) {
      sa.push_back(s);
      const SliceGeometry& g = study.slices[s].image.geometry;
      geometry.push_back(g);
      names.push_back(study.slices[s].name);
      given.push_back(givenBoundaries(o.initialContours, study.slices[s]));
      const int first = nearestFrame(given.back(), study.endDiastolicFrame, frames);
      start.push_back(first < 0 ? study.endDiastolicFrame : first);
      if (first >= 0)
        candidates.push_back({BloodPoolCandidate{given.back().at(first).centre, 0, 1, 1, 1}});
      else {
        std::vector<BloodPoolCandidate> found =
            poolCandidates(detagged[s], out.slices[s], study.endDiastolicFrame, g.pixelMm());
        // A click on this slice, else the seed projected on it: the pool it falls in.
        const auto click = std::find_if(o.points.begin(), o.points.end(),
                                        [&](const SlicePoint& p) { return p.slice == study.slices[s].name; });
        std::optional<Eigen::Vector3d> at;
        if (click != o.points.end()) {
          at = g.toPixel(click->x);
          if (offSlicePlane(g, *at))
            throw Error("points: the point of " + click->slice + " lies " + std::to_string(std::abs(at->z())) +
                        " mm off its plane");
        } else if (o.seed)
          at = g.toPixel(*o.seed);
        if (at && !detagged[s][0].inside(at->x(), at->y()))
          throw Error(study.slices[s].name + ": the " + (click != o.points.end() ? "clicked" : "seed") +
                      " point projects outside the image");
        candidates.push_back(at ? clickedCandidate(found, at->head<2>(), g.pixelMm()) : found);
      }
    }
  const std::vector<std::optional<Eigen::Vector2d>> centres = chooseLVCentres(candidates, geometry, names);

  // Contours through the cycle, each frame seeded by the previous one: end-diastole (or the
  // drawn frame nearest it) on every slice first, so that a wall far thinner than the others'
  // can be searched again. A drawn frame keeps the user's contours; the search around them
  // gives its intensity levels.
  std::vector<std::vector<ShortAxisBoundary>> bounds(sa.size(), std::vector<ShortAxisBoundary>(frames));
  const int ed = study.endDiastolicFrame;
  auto segmentFrame = [&](std::size_t i, int f, const ShortAxisBoundary* previous, const ShortAxisBoundaryOptions& bo) {
    const auto drawn = given[i].find(f);
    if (drawn != given[i].end())
      previous = &drawn->second;
    const Eigen::Vector2d c = previous && !previous->endo.empty() ? contourCentroid(previous->endo)
                                                                  : (previous ? previous->centre : *centres[i]);
    bounds[i][f] = shortAxisBoundary(detagged[sa[i]][f], c, study.slices[sa[i]].image.geometry.pixelMm(),
                                     forSlice(bo, !out.slices[sa[i]].families.empty()), previous);
    if (drawn != given[i].end()) {
      bounds[i][f].endo = drawn->second.endo;
      bounds[i][f].epi = drawn->second.epi;
    }
  };
  std::vector<double> wall(sa.size()), walls; // each slice's at end-diastole; those found
  for (std::size_t i = 0; i < sa.size(); ++i)
    if (centres[i]) {
      out.slices[sa[i]].centre = *centres[i];
      segmentFrame(i, start[i], nullptr, o.boundary);
      wall[i] = wallThicknessMm(bounds[i][start[i]], study.slices[sa[i]].image.geometry.pixelMm());
      walls.push_back(wall[i]);
    }
  const double typicalWall = median(walls);
  for (std::size_t i = 0; i < sa.size() && walls.size() >= 3; ++i)
    if (centres[i] && given[i].empty() && wall[i] < o.thinWallRatio * typicalWall) {
      ShortAxisBoundaryOptions bo = o.boundary;
      bo.expectedWallMm = typicalWall;
      segmentFrame(i, ed, nullptr, bo);
    }
  for (std::size_t i = 0; i < sa.size(); ++i) {
    if (!centres[i])
      continue; // its frames are left out below, with the reason
    step(study.slices[sa[i]].name + " contours");
    for (int f : frameOrder(start[i], frames))
      if (f != start[i]) {
        segmentFrame(i, f, &bounds[i][(f + frames - 1) % frames], o.boundary);
        step(study.slices[sa[i]].name + " contours");
      }
  }
  // A slice above the base shows a darker ring (no myocardium), one beyond the apex or on
  // another structure a darker "pool" than the LV blood of the other slices: compare. A pool
  // bright at end-diastole that darkens later is a small cavity closing at end-systole (kept:
  // an apical slice of a small heart scored 0.95-0.97 Dice in those frames).
  std::vector<std::vector<bool>> keep(sa.size(), std::vector<bool>(frames, true));
  std::vector<std::vector<bool>> paused(sa.size(), std::vector<bool>(frames, false)); // markers wait
  std::vector<std::size_t> stackOrder(sa.size()); // the SA slices from one end of the stack
  for (std::size_t i = 0; i < sa.size(); ++i)
    stackOrder[i] = i;
  std::sort(stackOrder.begin(), stackOrder.end(), [&](std::size_t a, std::size_t b) {
    return geometry[a].center().dot(geometry.front().normal()) < geometry[b].center().dot(geometry.front().normal());
  });
  std::vector<double> bloodAtEd;
  for (std::size_t i = 0; i < sa.size(); ++i)
    if (centres[i])
      bloodAtEd.push_back(bounds[i][ed].bloodLevel);
  const double typicalBloodAtEd = median(bloodAtEd);
  // The wall's level as a fraction of its own at end-diastole, against the other slices' (tag
  // fading and coil bias cancel, flowing blood does not enter): under 1 where a basal slice is
  // passing the base. And the wall/blood ratio against theirs: a wall darker than the others'.
  const std::vector<std::vector<double>> darkening = againstTheStudy(sa.size(), frames, centres, [&](std::size_t i, int f) {
    return bounds[i][f].wallLevel / std::max(1e-9, bounds[i][ed].wallLevel);
  });
  const std::vector<std::vector<double>> wallBlood = againstTheStudy(sa.size(), frames, centres, [&](std::size_t i, int f) {
    return bounds[i][f].wallLevel / std::max(1e-9, bounds[i][f].bloodLevel);
  });
  auto darkerWall = [&](std::size_t i, int f) { return wallBlood[i][f] < o.minWallRatio; };
  // The wall/blood ratio alone takes a small heart's basal slices for walls past the base (its
  // apical pools blur darker and raise the median), so later frames need the wall itself to
  // have darkened too; not at end-diastole, nor on a slice dark then (no level to judge by:
  // an apical slice whose tagged cavity hid at end-diastole, its "wall" the lung around it).
  std::vector<std::vector<bool>> confirmed(darkening.size(), std::vector<bool>(frames, true));
  for (std::size_t i = 0; i < darkening.size(); ++i)
    for (int f = 0; f < frames; ++f)
      confirmed[i][f] = f == ed || darkerWall(i, ed) || darkening[i][f] < o.confirmWallChangeRatio;
  std::vector<std::vector<const char*>> reasonsAt(frames, std::vector<const char*>(sa.size(), nullptr));
  std::vector<std::vector<bool>> dimAt(frames, std::vector<bool>(sa.size(), false)); // wall or pool darker
  for (int f = 0; f < frames; ++f) {
    std::vector<double> blood;
    for (std::size_t i = 0; i < sa.size(); ++i)
      if (centres[i])
        blood.push_back(bounds[i][f].bloodLevel);
    const double typicalBlood = median(blood);
    std::vector<const char*>& reasons = reasonsAt[f];
    std::vector<bool>& dim = dimAt[f];
    for (std::size_t i = 0; i < sa.size(); ++i) {
      const bool darkWall = !darkening.empty() && (darkening[i][f] < o.minWallChangeRatio ||
                                                   (darkerWall(i, f) && confirmed[i][f]));
      const bool darkPool = blood.size() >= 3 && bounds[i][f].bloodLevel < o.minBloodRatio * typicalBlood;
      dim[i] = darkWall || darkPool;
      const char*& reason = reasons[i];
      if (!centres[i])
        reason = kNoSeed;
      else if (given[i].count(f))
        reason = nullptr; // drawn by the user: the LV is there
      else if (darkWall)
        reason = kAboveBase;
      else if (darkPool && bounds[i][ed].bloodLevel < o.minBloodRatio * typicalBloodAtEd && given[i].empty())
        reason = kBeyondApex; // not on a slice the user drew: the LV is there (the apex stays)
      else if (bounds[i][f].epi.empty())
        reason = "no wall found";
    }
    keepBetweenLVSlices(reasons, stackOrder);
  }
  if (!darkening.empty())
    takeInFramesHalfPastTheBase(darkening, given, o.halfPastBaseDarkest, stackOrder, reasonsAt, dimAt);
  if (o.apicalCaps) {
    std::vector<bool> tagged(sa.size());
    for (std::size_t i = 0; i < sa.size(); ++i)
      tagged[i] = !out.slices[sa[i]].families.empty();
    keepApicalCaps(stackOrder, geometry, sa, detagged, tagged, o.boundary, o.apicalCap, bounds, reasonsAt, dimAt);
  }
  for (int f = 0; f < frames; ++f)
    for (std::size_t i = 0; i < sa.size(); ++i) {
      keep[i][f] = !reasonsAt[f][i];
      // Kept against its levels (a closing cavity, a slice between LV slices): its contours
      // stand, but its tags, pressed into a thick wall, are not followed (identity switches).
      paused[i][f] = keep[i][f] && dimAt[f][i] && !given[i].count(f);
      if (reasonsAt[f][i])
        ++out.slices[sa[i]].leftOut[reasonsAt[f][i]];
    }
  // Long-axis slices: rays from the LV axis of the same frame's short-axis contours. Their
  // boundaries join the short-axis ones (after them) for the marker step.
  std::vector<std::size_t> analysed = sa;
  const std::size_t saCount = sa.size();
  std::vector<AnnulusFrame> annulus(frames);
  for (std::size_t s = 0; s < S; ++s) {
    if (study.slices[s].role != SliceRole::LA)
      continue;
    analysed.push_back(s);
    bounds.emplace_back(frames);
    keep.emplace_back(frames, false);
    paused.emplace_back(frames, false);
    const StudyImage& sl = study.slices[s];
    const SliceGeometry& g = sl.image.geometry;
    std::map<int, ShortAxisBoundary> drawn = givenBoundaries(o.initialContours, sl);
    std::optional<ShortAxisBoundary> previous;
    // A frame's curves (found or drawn): kept, the next frame's start, and their endocardial
    // ends on the annulus when the frame has an LV axis.
    auto keepFrame = [&](int f, const ShortAxisBoundary& b, const std::optional<LVAxis>& axis) {
      previous = b;
      bounds.back()[f] = b;
      keep.back()[f] = true;
      if (axis && !b.endo.empty()) {
        annulus[f].towardsApex = axis->towardsApex;
        for (const Eigen::Vector2d& end : {b.endo.points.front(), b.endo.points.back()}) {
          annulus[f].points.push_back(g.toPatient(end.x(), end.y()));
          annulus[f].views.push_back(s);
        }
      }
      appendContour(out.contours, sl, f, "endo", b.endo);
      appendContour(out.contours, sl, f, "epi", b.epi);
      ++out.slices[s].framesWithContours;
    };
    for (int f : frameOrder(study.endDiastolicFrame, frames)) {
      std::vector<Eigen::Vector3d> c;
      std::vector<double> area, saWalls;
      Eigen::Vector3d saNormal = Eigen::Vector3d::UnitZ();
      for (std::size_t i = 0; i < saCount; ++i)
        if (keep[i][f] && !bounds[i][f].endo.empty()) {
          const SliceGeometry& gi = study.slices[sa[i]].image.geometry;
          const Eigen::Vector2d m = contourCentroid(bounds[i][f].endo);
          c.push_back(gi.toPatient(m.x(), m.y()));
          area.push_back(contourArea(bounds[i][f].endo));
          if (const double t = wallThicknessMm(bounds[i][f], gi.pixelMm()); t > 0)
            saWalls.push_back(t); // drawn curves need not pair point by point (0)
          saNormal = gi.normal();
        }
      const std::optional<LVAxis> lvAxis = lvAxisFromShortAxis(c, area, saNormal);
      if (const auto d = drawn.find(f); d != drawn.end()) { // kept as drawn
        d->second.endo.closed = d->second.epi.closed = false;
        keepFrame(f, d->second, lvAxis);
        continue;
      }
      if (!lvAxis) {
        ++out.slices[s].leftOut["no short-axis contour gives the LV axis"];
        previous.reset();
        continue;
      }
      const Eigen::Vector3d& mean = lvAxis->point;
      const Eigen::Vector3d& axis = lvAxis->towardsApex;
      const Eigen::Vector3d pc = g.toPixel(mean), pa = g.toPixel(mean + 10 * axis);
      const Eigen::Vector2d dir = (pa - pc).head<2>();
      const char* reason = nullptr;
      if (std::abs(pc.z()) > o.maxLongAxisOffsetMm)
        reason = "the plane misses the LV axis (no long-axis view of the LV)";
      else if (std::abs(axis.dot(g.normal())) > std::sin(45 * M_PI / 180) || dir.norm() < 1e-6)
        reason = "the plane does not run along the LV axis";
      else if (!detagged[s][f].inside(pc.x(), pc.y()))
        reason = "the LV axis lies off the image";
      if (reason) {
        ++out.slices[s].leftOut[reason];
        previous.reset();
        continue;
      }
      // The rays start mid-cavity. SA slices that cover less than the basal half of the
      // cavity (from the most basal centre to the apical endocardium along the axis): 40 % of
      // the way from the most basal centre to the apex. From half way the rays' span (155
      // degrees either side of the apex) missed the last 8-15 mm of wall below the base; from
      // the centres themselves the apex was lost (one slice: 5 px off; two or three basal
      // ones: cut flat 8 px short); 40 % put the curves' ends within 4 mm of the true base on
      // 7 one-slice phantom variants. A stack that reaches further keeps its centres' mean.
      Eigen::Vector2d origin = pc.head<2>();
      double basal = 0, apical = 0; // the end centres' distances along the axis from the mean
      for (const Eigen::Vector3d& x : c) {
        basal = std::min(basal, (x - mean).dot(axis));
        apical = std::max(apical, (x - mean).dot(axis));
      }
      if (const auto apex = poolEndAlong(detagged[s][f], origin, dir.normalized(), g.pixelMm())) {
        const Eigen::Vector2d from = g.toPixel(mean + basal * axis).head<2>();
        const Eigen::Vector2d last = g.toPixel(mean + apical * axis).head<2>();
        const double span = (*apex - from).dot(dir);
        if (span > 0 && (last - from).dot(dir) < 0.5 * span)
          origin = from + 0.4 * (*apex - from);
      }
      LongAxisBoundaryOptions lo = o.longAxis;
      lo.rays = forSlice(lo.rays, !out.slices[s].families.empty()); // open: no half-level bias model
      lo.expectedWallMm = saWalls.empty() ? typicalWall : median(saWalls); // this frame's SA wall
      lo.thinWallRatio = o.thinWallRatio;
      const ShortAxisBoundary b = longAxisBoundary(detagged[s][f], origin, dir.normalized(), g.pixelMm(), lo,
                                                   previous ? &*previous : nullptr);
      if (b.endo.empty() || b.epi.empty()) {
        ++out.slices[s].leftOut["no wall found along the LV axis"];
        previous.reset(); // the next frame searches afresh
        continue;
      }
      keepFrame(f, b, lvAxis);
    }
  }
  leaveOutAboveAnnulus(study, sa, ed, stackOrder, given, annulus, confirmed, keep, out);
  if (darkening.empty()) // fewer than three slices to compare
    leaveOutDarkenedWalls(bounds, sa, ed, given, o.minWallChangeRatio, keep, out);
  std::vector<SliceContoursOverCycle> overCycle;
  for (std::size_t i = 0; i < sa.size(); ++i)
    overCycle.push_back({study.slices[sa[i]].image.geometry, bounds[i], keep[i]});
  const std::vector<SliceConfidence> confidence = shortAxisConfidence(overCycle, ed);
  for (std::size_t i = 0; i < sa.size(); ++i)
    out.slices[sa[i]].confidence = confidence[i];
  const bool anyShortAxis = std::any_of(keep.begin(), keep.end(), [](const std::vector<bool>& k) {
    return std::find(k.begin(), k.end(), true) != k.end();
  });
  if (out.contours.empty() && !anyShortAxis)
    throw Error(study.source.string() + ": no slice shows the LV" + leftOutSummary(out.slices));
  // Markers: found at end-diastole (tags straight as applied), then tracked.
  for (std::size_t i = 0; i < analysed.size() && o.markers; ++i) {
    const std::size_t s = analysed[i];
    const StudyImage& sl = study.slices[s];
    const std::vector<TagFamily>& fam = out.slices[s].families;
    if (fam.empty())
      continue;
    double minSpacing = fam.front().spacing;
    for (const auto& f : fam)
      minSpacing = std::min(minSpacing, f.spacing);
    const double maxMove = 0.5 * minSpacing;
    // The end-diastolic endocardium is carried back from the next frame (below) after the
    // markers are born in it: a first pass carries it, the second finds the markers in the
    // wall that is written. Born in the first wall, the crossings between the two were lost
    // in every frame (8 of 110 on a sweep study: recall 0.874 over all frames, 0.942 now).
    const int next = (ed + 1) % frames; // where the endocardium is carried back from
    const bool carry = o.carryEndDiastolicEndocardium && i < sa.size() && next != ed && !given[i].count(ed) &&
                       keep[i][ed] && !paused[i][ed] && keep[i][next] && !paused[i][next];
    std::map<int, Filtered> filtered;
    for (int pass = carry ? 0 : 1; pass < 2; ++pass) {
      const bool carrying = pass == 0;
      std::vector<TrackedMarker> tracked;
      std::map<long, Eigen::Vector2d> atEndDiastole; // the grid markers' positions there, by id
      bool first = true, resumed = false, onLattice = false;
      for (int f : frameOrder(study.endDiastolicFrame, frames)) {
        if (!keep[i][f] || paused[i][f]) { // no myocardium, or unsure of it: its markers wait where they were
          resumed = !first; // the heart moves on meanwhile
          for (auto& m : tracked)
            m.velocity.setZero();
          first = false;
          continue;
        }
        const Contour2D& endo = bounds[i][f].endo;
        const Contour2D& epi = bounds[i][f].epi;
        // At end-diastole the tags outside still line up with the wall's: the image is taken whole.
        auto filter = [&] {
          const FloatImage image = frameImage(sl.image, f);
          Filtered out{!first && o.confineToWall ? wallModulation(image, detagged[s][f], endo, epi, minSpacing)
                                                 : tagModulation(image, detagged[s][f]),
                       {}};
          out.responses = gaborTagResponses(out.modulation, fam, o.gabor);
          return out;
        };
        const auto early = filtered.find(f); // the first pass's frames are filtered once
        const Filtered here = early != filtered.end() ? std::move(early->second) : filter();
        if (carrying)
          filtered.emplace(f, here);
        const FloatImage& modulation = here.modulation;
        const std::vector<TagFamilyResponse>& responses = here.responses;
        const bool atStart = first; // the markers' first frame (end-diastole), where they get their ids
        if (first) {
          first = false;
          const Eigen::Vector2d ref = endo.empty() ? bounds[i][f].centre : contourCentroid(endo);
          if (fam.size() >= 2) {
            std::vector<Eigen::Vector2d> crossings = detectTagCrossings(responses[0], responses[1], endo, epi);
            const std::optional<TagLattice> lattice =
                o.latticeMaxRms > 0 ? fitTagLattice(crossings, fam[0], fam[1], o.latticeMaxRms) : std::nullopt;
            if (lattice)
              crossings = latticeCrossings(*lattice, responses[0], responses[1], endo, epi);
            onLattice = lattice.has_value();
            tracked = numberedGridMarkers(crossings, fam[0], fam[1], ref, s);
          }
          for (int family = 0; family < static_cast<int>(std::min<std::size_t>(2, fam.size())); ++family)
            for (const char* kind : {"endo", "epi"})
              for (const ContourTagPoint& c : contourTagCrossings(responses[family], kind[1] == 'n' ? endo : epi)) {
                TrackedMarker m;
                m.kind = kind;
                m.family = family;
                const int line = tagLineIndex(fam[family], ref, c.p);
                m.i = family == 0 ? line : kNoLine;
                m.j = family == 1 ? line : kNoLine;
                m.id = (s + 1) * 100000L + (kind[1] == 'n' ? 10000L : 20000L) + 1000L * family + (line + 500);
                m.p = c.p;
                tracked.push_back(m);
              }
          out.slices[s].markersAtEndDiastole = static_cast<int>(tracked.size());
          for (const TrackedMarker& m : tracked)
            if (m.kind == "grid" && m.alive && m.visible)
              atEndDiastole[m.id] = m.p;
        } else {
          if (fam.size() >= 2) {
            trackGridMarkers(tracked, responses[0], responses[1], endo, epi,
                             resumed ? o.resumeMove * minSpacing : maxMove);
            resumed = false;
            if (o.coherenceMove > 0)
              dropIncoherentMarkers(tracked, minSpacing, o.coherenceMove * minSpacing);
            recoverGridMarkers(tracked, responses[0], responses[1], endo, epi, minSpacing, o.recoveryMove * minSpacing);
          }
          for (int family = 0; family < static_cast<int>(std::min<std::size_t>(2, fam.size())); ++family)
            for (const char* kind : {"endo", "epi"})
              trackContourMarkers(tracked, contourTagCrossings(responses[family], kind[1] == 'n' ? endo : epi), kind,
                                  family, maxMove);
        }
        if (carrying) {
          if (f == next) {
            carryEndocardiumBack(tracked, atEndDiastole, bounds[i][next].endo, bounds[i][ed].endo);
            break;
          }
          continue; // end-diastole: its markers are born again in the second pass
        }
        // Placement with a narrower window: less averaging over the strain around the crossing.
        std::vector<Eigen::Vector2d> placed;
        for (const auto& m : tracked)
          placed.push_back(m.p);
        if (o.localisationSigmaFactor > 0 && fam.size() >= 2 && !std::exchange(onLattice, false)) {
          GaborBankOptions narrow = o.gabor;
          narrow.sigmaFactor = o.localisationSigmaFactor;
          narrow.spacingSteps = narrow.angleSteps = 3;
          const auto fine = gaborTagResponses(modulation, fam, narrow);
          for (std::size_t k = 0; k < tracked.size(); ++k) {
            Eigen::Vector2d p = tracked[k].p;
            if (tracked[k].alive && tracked[k].kind == "grid" && refineTagCrossing(fine[0], fine[1], p) &&
                (p - tracked[k].p).norm() < 1.0)
              placed[k] = p;
          }
        }
        // After the first frame, within a third of a pixel of the endocardium a grid marker is
        // more often false than true (four sweeps: 59 % of those written there): a crossing in
        // the blood just past the wall, whose tags have faded, is placed in the wall (0.35 px
        // inward on average at the edges), and the endocardium found lies 0.1 px into the
        // cavity. Not at the first frame, where the blood is tagged like the wall and each
        // marker is written with the position it is embedded by; nor at the epicardium, where
        // the tags go on beyond the wall and the markers lost outnumber those kept wrongly.
        auto nearEndocardium = [&](const TrackedMarker& m, const Eigen::Vector2d& at) {
          return !atStart && m.kind == "grid" && o.endocardialMarkerMargin > 0 &&
                 contourDistance(endo, at) < o.endocardialMarkerMargin;
        };
        for (std::size_t k = 0; k < tracked.size(); ++k)
          if (const TrackedMarker& m = tracked[k]; m.alive && m.visible && !nearEndocardium(m, placed[k])) {
            MarkerPoint p;
            p.id = m.id;
            p.slice = sl.name;
            p.frame = f;
            p.i = m.i;
            p.j = m.j;
            p.kind = m.kind;
            p.u = placed[k].x();
            p.v = placed[k].y();
            p.x = sl.image.geometry.toPatient(p.u, p.v);
            out.markers.push_back(p);
          }
        step(sl.name + " markers");
      }
    }
  }
  // The SA contours of the frames kept, ahead of the long-axis ones (after the markers: the
  // end-diastolic endocardium may be carried back from the next frame by them).
  std::vector<ContourPoint> saContours;
  for (int f = 0; f < frames; ++f)
    for (std::size_t i = 0; i < sa.size(); ++i)
      if (keep[i][f]) {
        appendContour(saContours, study.slices[sa[i]], f, "endo", bounds[i][f].endo);
        appendContour(saContours, study.slices[sa[i]], f, "epi", bounds[i][f].epi);
        ++out.slices[sa[i]].framesWithContours;
      }
  out.contours.insert(out.contours.begin(), saContours.begin(), saContours.end());
  std::stable_sort(out.markers.begin(), out.markers.end(), [](const MarkerPoint& a, const MarkerPoint& b) {
    return a.frame != b.frame ? a.frame < b.frame : a.id < b.id;
  });
  return out;
}

} // namespace tagmesh
