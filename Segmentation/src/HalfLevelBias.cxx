#include "tagmesh/segmentation/HalfLevelBias.h"

#include "tagmesh/segmentation/HalfLevelEdge.h"
#include "tagmesh/segmentation/Median.h"
#include "tagmesh/segmentation/RayProfiles.h"

#include <algorithm>
#include <cmath>

namespace tagmesh {

FloatImage drawWallModel(const WallModel& m, int columns, int rows, const Eigen::Vector2d& origin)
{
  const int K = static_cast<int>(m.endo.size());
  FloatImage out(columns, rows);
  constexpr int kSub = 3;
  for (int v = 0; v < rows; ++v)
    for (int u = 0; u < columns; ++u) {
      double sum = 0;
      for (int b = 0; b < kSub; ++b)
        for (int a = 0; a < kSub; ++a) {
          const Eigen::Vector2d d =
              origin + Eigen::Vector2d(u + (a + 0.5) / kSub - 0.5, v + (b + 0.5) / kSub - 0.5) - m.centre;
          double t = (std::atan2(d.y(), d.x()) * 180.0 / M_PI - m.startAngleDeg) * K / 360.0;
          t -= K * std::floor(t / K);
          const int k0 = std::min(K - 1, static_cast<int>(t)), k1 = (k0 + 1) % K;
          const double w = t - k0;
          auto at = [&](const std::vector<double>& x) { return (1 - w) * x[k0] + w * x[k1]; };
          const double r = d.norm();
          sum += r < at(m.endo) ? m.blood : r < at(m.epi) ? at(m.wall) : at(m.outside);
        }
      out.at(u, v) = static_cast<float>(sum / (kSub * kSub));
    }
  return out;
}

namespace {

// What the search sees of `model` through `filters`: per ray, the endocardium (samples) and
// the wall's level.
std::pair<std::vector<double>, std::vector<double>> seenThrough(const WallModel& model,
                                                                const std::function<FloatImage(const FloatImage&)>& filters,
                                                                const std::vector<int>& window, double dr, double minGap)
{
  const int K = static_cast<int>(model.endo.size());
  // Around the wall, with room for the half-level search and the filters' reach beyond it.
  const double reach = *std::max_element(model.epi.begin(), model.epi.end()) + 8.0;
  const Eigen::Vector2d origin = (model.centre.array() - reach).floor().matrix();
  const int side = static_cast<int>(std::ceil(2 * reach)) + 2;
  const FloatImage seen = filters(drawWallModel(model, side, side, origin));
  std::vector<Eigen::Vector2d> dirs(K);
  for (int k = 0; k < K; ++k) {
    const double a = (model.startAngleDeg + 360.0 * k / K) * M_PI / 180.0;
    dirs[k] = {std::cos(a), std::sin(a)};
  }
  const RayProfiles p = rayProfiles(seen, model.centre - origin, dirs, dr, static_cast<int>(reach / dr));
  std::vector<int> endo(K);
  std::vector<double> wall(K);
  for (int k = 0; k < K; ++k) {
    endo[k] = static_cast<int>(std::lround(model.endo[k] / dr));
    const std::vector<double> mid =
        wallMiddle(p.samples[k], endo[k], static_cast<int>(std::lround(model.epi[k] / dr)) - endo[k]);
    wall[k] = mid.empty() ? model.wall[k] : median(mid);
  }
  return {halfLevelEndocardium(p.samples, endo, wall, window, p.last, dr, model.blood, minGap), wall};
}

} // namespace

std::vector<double> lessHalfLevelBias(const std::vector<double>& measured, const WallModel& seen,
                                      const std::function<FloatImage(const FloatImage&)>& filters,
                                      const std::vector<int>& window, double dr, double minGap, int rounds)
{
  // The model whose image the search sees as it saw the real one: its endocardium and wall
  // level moved by what the search still misses of them, round by round.
  WallModel m = seen;
  for (std::size_t k = 0; k < measured.size(); ++k)
    m.endo[k] = measured[k] * dr;
  for (int round = 0; round < rounds; ++round) {
    const auto [endo, wall] = seenThrough(m, filters, window, dr, minGap);
    for (std::size_t k = 0; k < measured.size(); ++k) {
      // Within the cavity's half and a pixel short of the epicardium (a lost search, no runaway).
      m.endo[k] = std::max(0.5 * measured[k] * dr, std::min(m.epi[k] - 1.0, m.endo[k] + (measured[k] - endo[k]) * dr));
      m.wall[k] += seen.wall[k] - wall[k];
    }
  }
  // The bias changes slowly round the wall; ray by ray the noise in each ray's levels came
  // back into it (untagged phantoms' endocardia 0.08 -> 0.11 px rms from the truth).
  const int K = static_cast<int>(measured.size()), half = std::max(1, K / 16);
  std::vector<double> out(K);
  for (int k = 0; k < K; ++k) {
    double shift = 0;
    for (int d = -half; d <= half; ++d) {
      const int j = ((k + d) % K + K) % K;
      shift += m.endo[j] / dr - measured[j];
    }
    out[k] = measured[k] + shift / (2 * half + 1);
  }
  return out;
}

} // namespace tagmesh
