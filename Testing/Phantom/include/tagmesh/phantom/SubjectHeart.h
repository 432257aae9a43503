#pragma once
// The phantom's subject: the generic LV shape under a seeded smooth non-rigid variation W,
// a contraction M(t) and a similarity S into scanner (patient LPS) coordinates:
//     x_scanner = S( M_t( W(X) ) ),   X in the generic model frame.
// Every map has a closed-form inverse, so images are rendered by pulling each pixel back to
// the material point it shows, and tags are evaluated where that material was at t = 0.
//
// M_t, in cylindrical coordinates (r, phi, z) about the LV axis of the subject frame:
//   z'   = z_a + (z - z_a) * lambda,           lambda = 1 - eps_L * c(t)  (apex fixed)
//   phi' = phi + c(t) * theta(z),              theta linear from apex to base (twist)
//   r'^2 = r^2 / lambda + K(z),                K = -kappa(z) * c(t) * r_endo(z)^2
// Its Jacobian determinant is exactly 1 for any K(z) (incompressible myocardium); K shrinks
// the cavity to the end-systolic ejection fraction and thickens the wall. kappa is constant
// unless `apicalSqueeze` > 0, which contracts the cavity more towards the apex (the small
// heart's apical cavity nearly closes at end-systole).
#include "tagmesh/phantom/LVShape.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>

namespace tagmesh::phantom {

struct SubjectHeart {
  LVShape shape;
  // W: r -> r (1 + rho(phi, z)), z -> z * axialStretch, with
  // rho = sum_k (cosCoef_k cos k phi + sinCoef_k sin k phi) (1 + slope_k * z / apexZ).
  double axialStretch = 1.0;
  std::array<double, 3> cosCoef{}, sinCoef{}, slope{};
  // S: x = scale * rotation * p + translation (rotation columns: model x, y, z in scanner).
  double scale = 1.0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  // M: contraction.
  double longitudinalShortening = 0.15; ///< at end-systole
  double twistApexDeg = 6.0, twistBaseDeg = -4.0;
  double ejectionFraction = 0.55;       ///< target at end-systole (sets kappa)
  double apicalSqueeze = 0.0;           ///< kappa(z) = kappa (1 + apicalSqueeze * z / z_apex)
  double rrInterval = 800.0, endSystole = 0.35, relaxation = 0.40; ///< ms, fractions of RR

  /// The subject for `seed`; `variation` scales the non-rigid part (0: the generic shape).
  static SubjectHeart make(std::uint64_t seed, double variation, double rrInterval);

  /// The small thick-walled heart of `--small-heart` (LVShape::small, EF 0.75, apical squeeze).
  void makeSmall();
  /// Longitudinal shortening such that the base centre moves `mm` (scanner) towards the apex
  /// at end-systole.
  void setBaseDescent(double mm);

  /// Contraction c(t) in [0, 1]: 0 at end-diastole (t = 0), 1 at end-systole.
  double contraction(double t) const;

  double rho(double phi, double z) const;
  Eigen::Vector3d vary(const Eigen::Vector3d& X) const;
  Eigen::Vector3d unvary(const Eigen::Vector3d& q) const;
  Eigen::Vector3d move(const Eigen::Vector3d& q, double c) const;
  Eigen::Vector3d unmove(const Eigen::Vector3d& p, double c) const;
  Eigen::Vector3d toScanner(const Eigen::Vector3d& p) const { return scale * (rotation * p) + translation; }
  Eigen::Vector3d fromScanner(const Eigen::Vector3d& x) const
  {
    return rotation.transpose() * (x - translation) / scale;
  }

  /// Scanner position at time t of the generic-frame material point X.
  Eigen::Vector3d materialToScanner(const Eigen::Vector3d& X, double t) const
  {
    return toScanner(move(vary(X), contraction(t)));
  }
  /// Pulls a scanner point back: X (generic frame) and xED (scanner position at t = 0).
  void scannerToMaterial(const Eigen::Vector3d& x, double t, Eigen::Vector3d& X, Eigen::Vector3d& xED) const;

  Eigen::Vector3d longAxis() const { return rotation.col(2); } ///< scanner, apex -> base
  double apexZ() const { return shape.apexZ() * axialStretch; } ///< subject frame

private:
  double kappa() const;
  double kappaAt(double z) const;
  double rhoAt(double cosPhi, double sinPhi, double z) const;
  double twistAt(double z, double c) const;
};

} // namespace tagmesh::phantom
