#include "CrossValidation.h"

#include "tagmesh/deformation/SurfaceDistance.h"
#include "tagmesh/segmentation/Error.h"

#include <algorithm>
#include <map>

namespace tagmesh::app {
namespace {

/// Distances of `P`'s rows to `surface`.
std::vector<double> distances(const Eigen::MatrixX3d& P, const TriangleMesh& surface)
{
  const Eigen::MatrixX3d Q = surfacePointPositions(embedOnSurface(P, surface), surface);
  std::vector<double> d(static_cast<std::size_t>(P.rows()));
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    d[static_cast<std::size_t>(i)] = (P.row(i) - Q.row(i)).norm();
  return d;
}

nlohmann::json stats(std::vector<double> d)
{
  if (d.empty())
    return {{"points", 0}};
  std::sort(d.begin(), d.end());
  double sum = 0;
  for (double x : d)
    sum += x;
  const std::size_t p95 = std::min(d.size() - 1, static_cast<std::size_t>(0.95 * static_cast<double>(d.size())));
  return {{"mean", sum / static_cast<double>(d.size())}, {"p95", d[p95]}, {"max", d.back()}, {"points", d.size()}};
}

std::vector<SliceContours> without(const std::vector<SliceContours>& s, const std::string& slice)
{
  std::vector<SliceContours> out;
  for (const SliceContours& c : s)
    if (c.slice != slice)
      out.push_back(c);
  return out;
}

Eigen::MatrixX3d points(const SliceContours& s)
{
  Eigen::MatrixX3d P(s.endo.rows() + s.epi.rows(), 3);
  P << s.endo, s.epi;
  return P;
}

} // namespace

nlohmann::json crossValidate(const CrossValidationInput& in, const PreparedModel& prepared, const TriangleMesh& input,
                             const FitRequest& r, const std::function<void(double)>& progress)
{
  std::vector<std::string> sa;
  for (const SliceContours& s : in.fitted)
    if (s.role == SliceRole::SA)
      sa.push_back(s.slice);
  if (sa.size() < 3)
    throw Error("fit --cross-validate: " + std::to_string(sa.size()) +
                " SA slices with contours; leaving one out needs at least 3");
  FitRequest exact = r;
  exact.makeExact();
  std::map<std::string, std::vector<double>> all; // method -> every held-out distance
  nlohmann::json slices = nlohmann::json::array();
  for (std::size_t k = 0; k < sa.size(); ++k) {
    if (progress)
      progress(static_cast<double>(k) / static_cast<double>(sa.size()));
    const auto ref = std::find_if(in.reference.begin(), in.reference.end(),
                                  [&](const SliceContours& s) { return s.slice == sa[k]; });
    const Eigen::MatrixX3d P = points(*ref);
    nlohmann::json row = {{"slice", sa[k]}};
    auto score = [&](const std::string& method, const TriangleMesh& surface) {
      const std::vector<double> d = distances(P, surface);
      row[method] = stats(d);
      all[method].insert(all[method].end(), d.begin(), d.end());
    };
    try {
      const SliceFit f = fitSlices(without(in.fitted, sa[k]), prepared, r);
      score("fit", f.checked.fit.fitted);
      score("tps", tpsBaseline(f, prepared.model, input));
    } catch (const Error& e) {
      row["fit"] = row["tps"] = {{"refused", e.what()}};
    }
    try {
      score("exact", fitSlices(without(in.given, sa[k]), prepared, exact).checked.fit.fitted);
    } catch (const Error& e) {
      row["exact"] = {{"refused", e.what()}};
    }
    slices.push_back(row);
  }
  nlohmann::json overall;
  for (const char* m : {"fit", "tps", "exact"})
    overall[m] = stats(all[m]);
  return {{"slices", slices}, {"overall", overall}};
}

} // namespace tagmesh::app
