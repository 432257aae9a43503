#include "tagmesh/phantom/BloodFlow.h"

#include "tagmesh/phantom/Random.h"

#include <cmath>

namespace tagmesh::phantom {
BloodFlow makeBloodFlow(int washoutFrames, double frameMs, std::uint64_t seed)
{
  BloodFlow f;
  f.washoutMs = washoutFrames * frameMs;
  f.fadeMs = f.washoutMs / 3;
  Random rng(hashSeed(seed, 0xb100d, 1));
  f.jet = rng.uniform(8.0, 12.0);
  f.swirl = rng.uniform(3.0, 6.0);
  if (rng.uniform() < 0.5) // its own statement: operand order is the compiler's choice
    f.swirl = -f.swirl;
  f.wave = rng.uniform(2.0, 4.0);
  const double wavelength = rng.uniform(40.0, 60.0);
  f.waveVector = rng.unitVector() / wavelength;
  f.waveDirection = rng.unitVector();
  f.wavePhase = rng.uniform(0, 2 * M_PI);
  return f;
}

Eigen::Vector3d flowDisplacement(const BloodFlow& f, const Eigen::Vector3d& q, double t)
{
  if (f.washoutMs <= 0)
    return Eigen::Vector3d::Zero();
  const double s = t / f.washoutMs;
  const double r2 = (q.x() * q.x() + q.y() * q.y()) / (f.coreRadius * f.coreRadius);
  const double core = std::exp(-r2);
  const Eigen::Vector3d swirlDir = Eigen::Vector3d(-q.y(), q.x(), 0) / f.coreRadius; // (r / R0) e_phi
  const double wave = f.wave * std::sin(2 * M_PI * f.waveVector.dot(q) + f.wavePhase);
  return s * (f.jet * core * Eigen::Vector3d::UnitZ() + f.swirl * core * swirlDir + wave * f.waveDirection);
}

} // namespace tagmesh::phantom
