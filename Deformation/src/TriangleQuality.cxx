#include "tagmesh/deformation/TriangleQuality.h"

#include "tagmesh/segmentation/Error.h"

#include <algorithm>
#include <cmath>

namespace tagmesh {

Eigen::VectorXd radiusRatios(const TriangleMesh& m)
{
  Eigen::VectorXd t(m.F.rows());
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Eigen::RowVector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm();
    // 2r/R = 8 A^2 / (s la lb lc), with 16 A^2 from Heron: (la+lb+lc)(-la+lb+lc)(la-lb+lc)(la+lb-lc).
    const double s = 0.5 * (la + lb + lc);
    const double prod = la * lb * lc;
    t[f] = prod > 0 ? std::max(0.0, (s - la) * (s - lb) * (s - lc) * 8.0 / prod) : 0.0;
  }
  return t;
}

QualityStats qualityStats(const Eigen::VectorXd& r, int bins)
{
  if (r.size() == 0)
    throw Error("triangle quality: the mesh has no triangles");
  if (bins < 1)
    throw Error("triangle quality: histogram needs at least one bin");
  QualityStats q;
  std::vector<double> v(r.data(), r.data() + r.size());
  std::sort(v.begin(), v.end());
  auto pct = [&v](double p) { return v[static_cast<std::size_t>(std::lround(p * (v.size() - 1)))]; };
  q.mean = r.mean();
  q.min = v.front();
  q.max = v.back();
  q.p5 = pct(0.05);
  q.p50 = pct(0.5);
  q.p95 = pct(0.95);
  q.histogram.assign(bins, 0);
  for (double x : v)
    ++q.histogram[std::min(bins - 1, static_cast<int>(x * bins))];
  return q;
}

} // namespace tagmesh
