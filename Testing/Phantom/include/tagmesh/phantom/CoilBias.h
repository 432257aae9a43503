#pragma once
// Receive-coil sensitivity (`--coil-bias F`): a smooth multiplicative field fixed in the
// scanner, B(x) = 1 + F g(x), applied to the signal before the noise (so the SNR varies over
// the image as with a surface coil). g is a low-order polynomial of d = x - centre,
//   p(d) = alpha (a . d) + (1 - alpha) (e . d)^2   (a: mostly anterior, the chest coil; e random),
// normalised by its minimum and maximum over every pixel centre of the plan, so that g spans
// exactly [-1, 1] over the field of view and B stays within 1 +/- F.
#include "tagmesh/phantom/ImagingPlan.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace tagmesh::phantom {

struct CoilField {
  double fraction = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d gradient = Eigen::Vector3d::UnitY(); ///< a, unit
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();     ///< e, unit
  double alpha = 1, scale = 1;                         ///< scale: mm, keeps p of order 1
  double pMin = -1, pMax = 1;                          ///< p over the field of view
};

CoilField makeCoilField(const ImagingPlan& plan, double fraction, std::uint64_t seed);

/// B(x), within [1 - F, 1 + F] over the field of view (clamped beyond it).
double coilSensitivity(const CoilField& field, const Eigen::Vector3d& x);

/// Multiplies a row-major signal image of geometry g by B at its pixel centres.
void applyCoilField(const CoilField& field, const SliceGeometry& g, std::vector<double>& signal);

} // namespace tagmesh::phantom
