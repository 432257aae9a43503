#pragma once
// The generic LV: a truncated prolate-spheroidal shell in the model frame (mm): z is the
// long axis pointing from apex to base, the base plane is z = 0, the axis is x = y = 0.
#include <Eigen/Core>

namespace tagmesh::phantom {

/// Prolate spheroid r^2/b^2 + (z - zc)^2/a^2 = 1 (a: long semi-axis, b: short).
struct Spheroid {
  double a = 0, b = 0, zc = 0;
  /// Radius of the section at height z (0 outside the spheroid's z range).
  double radiusAt(double z) const;
  /// Scaled level value: < 0 inside, 0 on the surface, about (distance / b) near it.
  double level(double r, double z) const;
  /// Volume of the part with z <= zTop, mm^3 (exact).
  double capVolume(double zTop) const;
};

struct LVShape {
  Spheroid endo{60.0, 24.0, -25.0}; ///< cavity: about 115 mL below the base
  Spheroid epi{69.0, 34.0, -25.0};  ///< wall about 10 mm at the equator, 9 mm at the apex
  double baseZ = 0.0;

  double apexZ() const { return epi.zc - epi.a; }
  double myocardialVolume() const { return epi.capVolume(baseZ) - endo.capVolume(baseZ); }
  double cavityVolume() const { return endo.capVolume(baseZ); }
  enum class Region { Outside, Myocardium, Cavity, AboveBase };
  Region classify(double r, double z) const;

  /// A small LV with thick walls (`--small-heart`): cavity about 45 mL, wall 11-14 mm at
  /// end-diastole, the cavity about 15 mm across 68 mm below the base (the apical SA slice).
  static LVShape small();
};

} // namespace tagmesh::phantom
