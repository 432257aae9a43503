#include "tagmesh/phantom/SubjectHeart.h"

#include "tagmesh/phantom/Random.h"
#include "tagmesh/phantom/Degrees.h"

#include <algorithm>
#include <cmath>

namespace tagmesh::phantom {
namespace {


Eigen::Matrix3d rotationAbout(const Eigen::Vector3d& axis, double angle)
{
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

} // namespace

SubjectHeart SubjectHeart::make(std::uint64_t seed, double variation, double rrInterval)
{
  SubjectHeart h;
  h.rrInterval = rrInterval;
  Random rng(hashSeed(seed, 0x5ab1ec7));
  const double amp[3] = {0.03, 0.04, 0.015};
  for (int k = 0; k < 3; ++k) {
    h.cosCoef[k] = variation * amp[k] * rng.uniform(-1, 1);
    h.sinCoef[k] = variation * amp[k] * rng.uniform(-1, 1);
    h.slope[k] = rng.uniform(-0.5, 0.5);
  }
  h.axialStretch = 1.0 + variation * rng.uniform(-0.05, 0.05);
  h.scale = rng.uniform(0.97, 1.07);

  // Long axis: the apex points anterior, left and inferior (LPS), perturbed by up to ~10 deg.
  Eigen::Vector3d apexDir(0.6, -0.45, -0.65);
  apexDir.normalize();
  // Draws in sequence (the order of function arguments is the compiler's choice): z, y, x, the
  // order GCC used when ExampleData was made.
  const double tz = rng.uniform(-1, 1), ty = rng.uniform(-1, 1), tx = rng.uniform(-1, 1);
  Eigen::Vector3d tilt(tx, ty, tz);
  tilt -= tilt.dot(apexDir) * apexDir;
  if (tilt.norm() > 1e-9)
    apexDir = rotationAbout(tilt, rng.uniform(0, 10) * kDeg) * apexDir;
  const Eigen::Vector3d ez = -apexDir;
  // The septum (model -x) faces the RV: towards the patient's right and anterior.
  Eigen::Vector3d septum(-0.75, -0.6, 0.1);
  septum -= septum.dot(ez) * ez;
  septum.normalize();
  septum = rotationAbout(ez, rng.uniform(-10, 10) * kDeg) * septum;
  const Eigen::Vector3d ex = -septum;
  h.rotation.col(0) = ex;
  h.rotation.col(1) = ez.cross(ex);
  h.rotation.col(2) = ez;
  const double dz = rng.uniform(-8, 8), dy = rng.uniform(-8, 8), dx = rng.uniform(-8, 8);
  h.translation = Eigen::Vector3d(15, -5, 25) + Eigen::Vector3d(dx, dy, dz);
  return h;
}

double SubjectHeart::contraction(double t) const
{
  const double T = rrInterval;
  double s = std::fmod(t, T);
  if (s < 0)
    s += T;
  const double tes = endSystole * T, trel = relaxation * T;
  if (s <= tes)
    return 0.5 * (1 - std::cos(M_PI * s / tes));
  if (s <= tes + trel)
    return 0.5 * (1 + std::cos(M_PI * (s - tes) / trel));
  return 0.0;
}

double SubjectHeart::rho(double phi, double z) const
{
  return rhoAt(std::cos(phi), std::sin(phi), z);
}

double SubjectHeart::rhoAt(double c1, double s1, double z) const
{
  // cos/sin of 2 phi and 3 phi by the angle-addition recurrences (no trig in the hot path).
  const double c2 = c1 * c1 - s1 * s1, s2 = 2 * s1 * c1;
  const double c3 = c2 * c1 - s2 * s1, s3 = s2 * c1 + c2 * s1;
  const double zhat = z / shape.apexZ();
  return (cosCoef[0] * c1 + sinCoef[0] * s1) * (1 + slope[0] * zhat) +
         (cosCoef[1] * c2 + sinCoef[1] * s2) * (1 + slope[1] * zhat) +
         (cosCoef[2] * c3 + sinCoef[2] * s3) * (1 + slope[2] * zhat);
}

namespace {

// Unit direction of (x, y) about the axis; the axis itself gets phi = 0.
void direction(double x, double y, double& c, double& s)
{
  const double r = std::hypot(x, y);
  if (r > 0) {
    c = x / r;
    s = y / r;
  } else {
    c = 1;
    s = 0;
  }
}

} // namespace

Eigen::Vector3d SubjectHeart::vary(const Eigen::Vector3d& X) const
{
  double c, s;
  direction(X.x(), X.y(), c, s);
  const double f = 1 + rhoAt(c, s, X.z());
  return {X.x() * f, X.y() * f, X.z() * axialStretch};
}

Eigen::Vector3d SubjectHeart::unvary(const Eigen::Vector3d& q) const
{
  const double z = q.z() / axialStretch;
  double c, s;
  direction(q.x(), q.y(), c, s);
  const double f = 1 + rhoAt(c, s, z);
  return {q.x() / f, q.y() / f, z};
}

double SubjectHeart::kappa() const
{
  // Cavity volume ratio at end-systole is 1 - lambda * kappa (per unit height).
  return ejectionFraction / (1 - longitudinalShortening);
}

double SubjectHeart::kappaAt(double z) const
{
  if (apicalSqueeze == 0)
    return kappa();
  return kappa() * (1 + apicalSqueeze * std::clamp(z / apexZ(), 0.0, 1.0));
}

void SubjectHeart::makeSmall()
{
  shape = LVShape::small();
  // EF 0.75 with a squeeze of 0.25 leaves the apical cavity 6 % of its ED area near the apex
  // (1 - 0.75 x 1.25) and about 17 % at the apical SA slice (through-plane motion included).
  ejectionFraction = 0.75;
  apicalSqueeze = 0.25;
}

void SubjectHeart::setBaseDescent(double mm)
{
  // The base (z = 0) moves by -z_apex * eps_L in the subject frame, times scale in the scanner.
  longitudinalShortening = mm / (scale * -apexZ());
}

double SubjectHeart::twistAt(double z, double c) const
{
  const double za = apexZ();
  return c * kDeg * (twistApexDeg + (twistBaseDeg - twistApexDeg) * (z - za) / (0 - za));
}

Eigen::Vector3d SubjectHeart::move(const Eigen::Vector3d& q, double c) const
{
  if (c == 0)
    return q;
  const double za = apexZ();
  const double lambda = 1 - longitudinalShortening * c;
  const double rEndo = shape.endo.radiusAt(q.z() / axialStretch);
  const double K = -kappaAt(q.z()) * c * rEndo * rEndo;
  const double r2 = q.x() * q.x() + q.y() * q.y();
  const double rn2 = r2 / lambda + K;
  // Radial scale rn / r; only blood near the axis can be squeezed to rn = 0.
  const double f = (rn2 > 0 && r2 > 0) ? std::sqrt(rn2 / r2) : 0.0;
  const double th = twistAt(q.z(), c);
  const double ct = std::cos(th), st = std::sin(th);
  return {f * (ct * q.x() - st * q.y()), f * (st * q.x() + ct * q.y()), za + (q.z() - za) * lambda};
}

Eigen::Vector3d SubjectHeart::unmove(const Eigen::Vector3d& p, double c) const
{
  if (c == 0)
    return p;
  const double za = apexZ();
  const double lambda = 1 - longitudinalShortening * c;
  const double z = za + (p.z() - za) / lambda;
  const double rEndo = shape.endo.radiusAt(z / axialStretch);
  const double K = -kappaAt(z) * c * rEndo * rEndo;
  const double rn2 = p.x() * p.x() + p.y() * p.y();
  const double r = std::sqrt(lambda * (rn2 - K));
  double cx, sx;
  direction(p.x(), p.y(), cx, sx);
  const double th = twistAt(z, c);
  const double ct = std::cos(th), st = std::sin(th);
  // Rotate the direction back by theta.
  return {r * (ct * cx + st * sx), r * (ct * sx - st * cx), z};
}

void SubjectHeart::scannerToMaterial(const Eigen::Vector3d& x, double t, Eigen::Vector3d& X,
                                     Eigen::Vector3d& xED) const
{
  const Eigen::Vector3d q = unmove(fromScanner(x), contraction(t));
  xED = toScanner(q);
  X = unvary(q);
}

} // namespace tagmesh::phantom
