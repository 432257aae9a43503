#include "tagmesh/phantom/TruthMarkers.h"

#include <Eigen/Dense>

#include <cmath>

namespace tagmesh::phantom {

long markerId(int sliceIndex, int i, int j) { return (sliceIndex + 1) * 10000L + (i + 50) * 100L + (j + 50); }

std::vector<std::vector<TruthMarker>> truthMarkers(const Anatomy& anatomy, const ImagingPlan& plan, int sliceIndex,
                                                   const std::vector<double>& times)
{
  const PlannedSlice& slice = plan.slices[sliceIndex];
  std::vector<std::vector<TruthMarker>> out(times.size());
  if (slice.role != SliceRole::SA || slice.tags.size() != 2)
    return out;
  const SubjectHeart& h = anatomy.heart();
  const SliceGeometry& g = slice.geometry;
  const Eigen::Vector3d n = g.normal();
  const Eigen::Vector3d n1 = slice.tags[0].normal, n2 = slice.tags[1].normal;
  const Eigen::Vector3d p0 = plan.tagOrigin - n * n.dot(plan.tagOrigin - g.origin);
  const double s = plan.tagSpacing;
  // Tag coordinates of the in-plane point p0 + a n1 + b n2 at time t (the LV's own map, smooth
  // everywhere, so Newton steps may cross tissue boundaries).
  // With a breath-hold shift the heart sits at x - shift while the tag planes stay in the scanner.
  const Eigen::Vector3d shift = slice.heartShift;
  auto G = [&](const Eigen::Vector2d& ab, double c) {
    const Eigen::Vector3d x = p0 + ab[0] * n1 + ab[1] * n2;
    const Eigen::Vector3d xED = h.toScanner(h.unmove(h.fromScanner(x - shift), c)) + shift;
    return Eigen::Vector2d(tagCoordinate(plan, slice.tags[0], xED), tagCoordinate(plan, slice.tags[1], xED));
  };
  const int range = static_cast<int>(std::ceil(60.0 * h.scale / s));
  for (int i = -range; i <= range; ++i)
    for (int j = -range; j <= range; ++j) {
      Eigen::Vector2d ab(i * s, j * s); // exact at t = 0; warm start for the next frame
      for (std::size_t f = 0; f < times.size(); ++f) {
        const double c = h.contraction(times[f]);
        const Eigen::Vector2d target(i, j);
        bool converged = false;
        for (int it = 0; it < 30; ++it) {
          const Eigen::Vector2d r = G(ab, c) - target;
          if (r.norm() < 1e-10) {
            converged = true;
            break;
          }
          constexpr double e = 1e-5;
          Eigen::Matrix2d J;
          J.col(0) = (G(ab + Eigen::Vector2d(e, 0), c) - G(ab - Eigen::Vector2d(e, 0), c)) / (2 * e);
          J.col(1) = (G(ab + Eigen::Vector2d(0, e), c) - G(ab - Eigen::Vector2d(0, e), c)) / (2 * e);
          ab -= J.partialPivLu().solve(r);
        }
        if (!converged)
          continue;
        const Eigen::Vector3d x = p0 + ab[0] * n1 + ab[1] * n2;
        if (anatomy.inMyocardium(x, times[f], shift))
          out[f].push_back({markerId(sliceIndex, i, j), i, j, x});
      }
    }
  return out;
}

} // namespace tagmesh::phantom
