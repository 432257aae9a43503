#include "SweepScores.h"

#include "tagmesh/segmentation/SegmentationAgreement.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace tagmesh::sweep {
namespace {

using SliceFrame = std::pair<std::string, int>;

std::map<SliceFrame, std::vector<const MarkerPoint*>> bySliceFrame(const std::vector<MarkerPoint>& m)
{
  std::map<SliceFrame, std::vector<const MarkerPoint*>> out;
  for (const MarkerPoint& p : m)
    if (p.kind == "grid")
      out[{p.slice, p.frame}].push_back(&p);
  return out;
}

} // namespace

double minSaDiceAt(const std::vector<ContourPoint>& result, const std::vector<ContourPoint>& truth, int frame)
{
  double m = NAN;
  for (const ContourAgreement& a : compareContours(result, truth))
    if (a.frame == frame && a.inReference && a.slice.rfind("SA", 0) == 0) {
      const double d = a.inResult ? a.dice : 0.0;
      m = std::isnan(m) ? d : std::min(m, d);
    }
  return m;
}

double largestMove(const std::vector<ContourPoint>& given, const std::vector<ContourPoint>& result)
{
  std::map<std::tuple<std::string, int, std::string, int>, Eigen::Vector3d> at;
  for (const ContourPoint& c : result)
    at[{c.slice, c.frame, c.label, c.index}] = c.x;
  double m = 0;
  for (const ContourPoint& c : given) {
    const auto it = at.find({c.slice, c.frame, c.label, c.index});
    m = std::max(m, it == at.end() ? INFINITY : (it->second - c.x).norm());
  }
  return m;
}

double SegmentationScores::recall() const { return truthMarkers ? double(matchedMarkers) / truthMarkers : NAN; }
double SegmentationScores::precision() const { return resultMarkers ? double(matchedMarkers) / resultMarkers : NAN; }

SegmentationScores scoreSegmentation(const std::vector<ContourPoint>& resultContours,
                                     const std::vector<ContourPoint>& truthContours,
                                     const std::vector<MarkerPoint>& resultMarkers,
                                     const std::vector<MarkerPoint>& truthMarkers, double radiusPx)
{
  SegmentationScores s;
  s.minSaDice = NAN;
  std::map<std::string, std::vector<double>> perSlice;
  std::vector<double> la;
  for (const ContourAgreement& a : compareContours(resultContours, truthContours)) {
    if (!a.inReference)
      continue;
    const bool sa = a.slice.rfind("SA", 0) == 0;
    if (!sa && a.inResult)
      la.push_back(std::max(a.endoDistance, a.epiDistance));
    if (sa)
      perSlice[a.slice].push_back(a.inResult ? a.dice : 0.0);
    if (!a.inResult) {
      ++(sa ? s.saMissing : s.laMissing);
    } else if (sa) {
      ++s.saCompared;
      s.minSaDice = std::isnan(s.minSaDice) ? a.dice : std::min(s.minSaDice, a.dice);
    }
  }
  s.laDistancePx = NAN;
  if (!la.empty()) {
    std::nth_element(la.begin(), la.begin() + la.size() / 2, la.end());
    s.laDistancePx = la[la.size() / 2];
  }
  for (auto& [slice, d] : perSlice) {
    std::sort(d.begin(), d.end());
    s.sliceDice[slice] = d[d.size() / 2];
  }
  // Markers: one to one, nearest pairs first, per slice frame.
  const auto truth = bySliceFrame(truthMarkers), result = bySliceFrame(resultMarkers);
  std::map<std::pair<std::string, long>, long> pairedWith; // (slice, result id) -> truth id
  std::vector<double> errors;
  for (const auto& [key, t] : truth)
    s.truthMarkers += static_cast<int>(t.size());
  for (const auto& [key, r] : result) {
    s.resultMarkers += static_cast<int>(r.size());
    const auto it = truth.find(key);
    if (it == truth.end())
      continue;
    const auto& t = it->second;
    std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
    for (std::size_t i = 0; i < r.size(); ++i)
      for (std::size_t j = 0; j < t.size(); ++j) {
        const double d = std::hypot(r[i]->u - t[j]->u, r[i]->v - t[j]->v);
        if (d <= radiusPx)
          pairs.emplace_back(d, i, j);
      }
    std::sort(pairs.begin(), pairs.end());
    std::vector<bool> usedR(r.size()), usedT(t.size());
    for (const auto& [d, i, j] : pairs) {
      if (usedR[i] || usedT[j])
        continue;
      usedR[i] = usedT[j] = true;
      ++s.matchedMarkers;
      errors.push_back(d);
      const auto [at, fresh] = pairedWith.emplace(std::make_pair(key.first, r[i]->id), t[j]->id);
      if (!fresh && at->second != t[j]->id) {
        ++s.identitySwitches;
        at->second = t[j]->id;
      }
    }
  }
  s.medianErrorPx = NAN;
  if (!errors.empty()) {
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    s.medianErrorPx = errors[errors.size() / 2];
  }
  return s;
}

} // namespace tagmesh::sweep
