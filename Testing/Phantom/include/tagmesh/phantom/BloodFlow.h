#pragma once
// Blood tag wash-out (`--blood-washout-frames N`): the blood's tag contrast fades with time
// constant N * frame interval / 3 (exp(-3) < 5 % after N frames), and while it lasts the
// blood tags are bent by a smooth flow displacement D(q, t) of the blood's ED position q
// (subject frame), growing linearly over the wash-out time:
//   D = (t / T_w) [ jet exp(-r^2/R0^2) e_z + swirl (r/R0) exp(-r^2/R0^2) e_phi
//                   + wave sin(2 pi k.q + psi) e_w ],
// a jet along the LV axis (ejection towards the base, 8-12 mm over T_w: systolic blood moves
// 20-40 mm in 40 ms, so blood tags bend long before they fade), a swirl about it, and a
// gentle wave that also bends the RV's blood tags.
#include <Eigen/Core>

#include <cstdint>

namespace tagmesh::phantom {

struct BloodFlow {
  double fadeMs = 60;      ///< tag contrast time constant of blood
  double washoutMs = 0;    ///< T_w = N frame intervals; 0: no flow displacement
  double jet = 0, swirl = 0, wave = 0, coreRadius = 18; ///< mm
  Eigen::Vector3d waveVector = Eigen::Vector3d::Zero();  ///< 1/mm
  Eigen::Vector3d waveDirection = Eigen::Vector3d::UnitZ();
  double wavePhase = 0;
};

BloodFlow makeBloodFlow(int washoutFrames, double frameMs, std::uint64_t seed);

/// Displacement (subject frame, mm) of the blood tag pattern at ED position q and time t.
Eigen::Vector3d flowDisplacement(const BloodFlow& flow, const Eigen::Vector3d& q, double t);

} // namespace tagmesh::phantom
