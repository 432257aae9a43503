#include "tagmesh/phantom/CavityStructures.h"

#include "tagmesh/phantom/Random.h"
#include "tagmesh/phantom/Degrees.h"

#include <algorithm>
#include <cmath>

namespace tagmesh::phantom {
namespace {


double wrapAngle(double a) { return std::remainder(a, 2 * M_PI); }

bool inMuscle(const PapillaryMuscle& m, const WallPoint& w)
{
  const double u = (w.z - m.zCentre) / m.zHalf;
  if (u * u >= 1)
    return false;
  const double rho = m.radius * std::sqrt(1 - u * u);
  const double s = w.radius * wrapAngle(w.phi - m.phi);
  const double dd = w.depth - 0.6 * rho;
  return dd * dd + s * s < rho * rho;
}

bool inTrabecula(const Trabecula& tr, const WallPoint& w)
{
  if (w.z <= tr.zLow || w.z >= tr.zHigh)
    return false;
  const double s = w.radius * wrapAngle(w.phi - tr.phi - tr.twist * (w.z - tr.zLow));
  const double across = 1 - (s / tr.halfWidth) * (s / tr.halfWidth);
  return across > 0 && w.depth < tr.depth * std::sin(M_PI * (w.z - tr.zLow) / (tr.zHigh - tr.zLow)) * across;
}

} // namespace

CavityStructures makeCavityStructures(const LVShape& shape, std::uint64_t seed)
{
  Random rng(hashSeed(seed, 0xca7e5, 1));
  CavityStructures out;
  const double zApex = shape.endo.zc - shape.endo.a, length = shape.baseZ - zApex;
  // Anterolateral (between the lateral wall, 0, and the anterior wall, -90 degrees) and
  // posteromedial (inferior wall, towards the septum at 180), from the apical third to
  // mid-ventricle (42 % +/- 25 % of the cavity length above its apex), 8-10 mm across.
  for (double phi0 : {-45.0, 105.0}) {
    PapillaryMuscle m;
    m.phi = (phi0 + rng.uniform(-12, 12)) * kDeg;
    m.zCentre = zApex + length * rng.uniform(0.39, 0.45);
    m.zHalf = length * rng.uniform(0.23, 0.27);
    m.radius = 0.5 * rng.uniform(8.0, 10.0);
    out.muscles.push_back(m);
  }
  // Trabeculae: thin oblique ridges, 1-2.5 mm deep, mostly in the apical half.
  for (int k = 0; k < 14; ++k) {
    Trabecula tr;
    tr.phi = rng.uniform(-M_PI, M_PI);
    tr.twist = rng.uniform(-0.012, 0.012);
    tr.zLow = zApex + length * rng.uniform(0.03, 0.12);
    tr.zHigh = zApex + length * rng.uniform(0.4, 0.75);
    tr.depth = rng.uniform(1.0, 2.5);
    tr.halfWidth = rng.uniform(0.8, 1.5);
    out.trabeculae.push_back(tr);
  }
  return out;
}

WallPoint wallPoint(const SubjectHeart& h, const Eigen::Vector3d& q, double c)
{
  const Eigen::Vector3d X = h.unvary(q);
  WallPoint w;
  w.phi = std::atan2(X.y(), X.x());
  w.z = X.z();
  w.radius = h.shape.endo.radiusAt(X.z()) * (1 + h.rho(w.phi, X.z()));
  const Eigen::Vector3d endo(w.radius * std::cos(w.phi), w.radius * std::sin(w.phi), q.z());
  const Eigen::Vector3d p = h.move(q, c), e = h.move(endo, c);
  const double rNow = std::hypot(p.x(), p.y()), rEndoNow = std::hypot(e.x(), e.y());
  const double k = w.radius > 0 ? rEndoNow / w.radius : 1.0;
  w.depth = (rEndoNow - rNow) * k;
  return w;
}

Eigen::Vector3d wallPointAtED(const WallPoint& w, double zSubject)
{
  const double r = std::max(0.0, w.radius - w.depth);
  return {r * std::cos(w.phi), r * std::sin(w.phi), zSubject};
}

bool inCavityStructure(const CavityStructures& s, const WallPoint& w)
{
  for (const PapillaryMuscle& m : s.muscles)
    if (inMuscle(m, w))
      return true;
  for (const Trabecula& tr : s.trabeculae)
    if (inTrabecula(tr, w))
      return true;
  return false;
}

} // namespace tagmesh::phantom
