#include "tagmesh/phantom/ShellMesh.h"

#include <algorithm>
#include <cmath>

namespace tagmesh::phantom {
namespace {

struct Builder {
  std::vector<Eigen::Vector3d> V;
  std::vector<Eigen::Vector3i> F;
  std::vector<int> region;

  int add(const Eigen::Vector3d& p, SurfaceRegion r)
  {
    V.push_back(p);
    region.push_back(static_cast<int>(r));
    return static_cast<int>(V.size()) - 1;
  }
  /// Triangles between two rings of equal size (or a pole when `a` has one vertex),
  /// flipped when `flip` so that the caller controls the orientation.
  void strip(const std::vector<int>& a, const std::vector<int>& b, bool flip)
  {
    const int n = static_cast<int>(b.size());
    auto tri = [&](int x, int y, int z) { F.push_back(flip ? Eigen::Vector3i(x, z, y) : Eigen::Vector3i(x, y, z)); };
    for (int m = 0; m < n; ++m) {
      const int m1 = (m + 1) % n;
      if (a.size() == 1) {
        tri(a[0], b[m], b[m1]);
      } else {
        tri(a[m], b[m], b[m1]);
        tri(a[m], b[m1], a[m1]);
      }
    }
  }
  TriangleMesh mesh() const
  {
    TriangleMesh m;
    m.V.resize(V.size(), 3);
    m.F.resize(F.size(), 3);
    for (std::size_t i = 0; i < V.size(); ++i)
      m.V.row(i) = V[i].transpose();
    for (std::size_t i = 0; i < F.size(); ++i)
      m.F.row(i) = F[i].transpose();
    return m;
  }
};

/// Rings of a spheroid from the apex (a single pole vertex) up to the base plane.
std::vector<std::vector<int>> wallRings(Builder& b, const Spheroid& s, double baseZ, int nPhi, int nRings,
                                        SurfaceRegion r)
{
  const double tauBase = std::acos(std::clamp((s.zc - baseZ) / s.a, -1.0, 1.0));
  std::vector<std::vector<int>> rings;
  rings.push_back({b.add(Eigen::Vector3d(0, 0, s.zc - s.a), r)});
  for (int k = 1; k <= nRings; ++k) {
    const double tau = tauBase * k / nRings;
    const double rad = s.b * std::sin(tau);
    const double z = k == nRings ? baseZ : s.zc - s.a * std::cos(tau);
    std::vector<int> ring;
    for (int m = 0; m < nPhi; ++m) {
      const double phi = 2 * M_PI * m / nPhi;
      ring.push_back(b.add(Eigen::Vector3d(rad * std::cos(phi), rad * std::sin(phi), z), r));
    }
    rings.push_back(ring);
  }
  return rings;
}

} // namespace

ShellMesh makeShellMesh(const LVShape& shape, int nPhi, int nRings, int nBase)
{
  Builder b;
  const auto endo = wallRings(b, shape.endo, shape.baseZ, nPhi, nRings, SurfaceRegion::Endo);
  const auto epi = wallRings(b, shape.epi, shape.baseZ, nPhi, nRings, SurfaceRegion::Epi);
  // (ring k [m], ring k+1 [m], ring k+1 [m+1]) with phi increasing has its normal towards
  // the axis and the base: inward for the epicardium (flipped), outward of the myocardium
  // (into the cavity) for the endocardium (kept).
  for (std::size_t k = 0; k + 1 < epi.size(); ++k) {
    b.strip(epi[k], epi[k + 1], true);
    b.strip(endo[k], endo[k + 1], false);
  }
  // Base annulus from the endo rim to the epi rim, facing +z.
  std::vector<int> prev = endo.back();
  for (int k = 1; k <= nBase; ++k) {
    std::vector<int> ring;
    if (k == nBase) {
      ring = epi.back();
    } else {
      for (int m = 0; m < nPhi; ++m) {
        const Eigen::Vector3d p = b.V[endo.back()[m]] + (b.V[epi.back()[m]] - b.V[endo.back()[m]]) * k / nBase;
        ring.push_back(b.add(p, SurfaceRegion::Base));
      }
    }
    b.strip(prev, ring, false); // inner -> outer ring: normal +z
    prev = ring;
  }
  ShellMesh out;
  out.mesh = b.mesh();
  out.region = b.region;
  return out;
}

TriangleMesh makeCavityMesh(const LVShape& shape, int nPhi, int nRings)
{
  Builder b;
  const auto endo = wallRings(b, shape.endo, shape.baseZ, nPhi, nRings, SurfaceRegion::Endo);
  for (std::size_t k = 0; k + 1 < endo.size(); ++k)
    b.strip(endo[k], endo[k + 1], true);
  const int centre = b.add(Eigen::Vector3d(0, 0, shape.baseZ), SurfaceRegion::Base);
  b.strip({centre}, endo.back(), false);
  return b.mesh();
}

} // namespace tagmesh::phantom
