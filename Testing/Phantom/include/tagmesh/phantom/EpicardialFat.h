#pragma once
// Epicardial fat (`--epicardial-fat MM`): a layer of fat signal on the LV epicardium, in the
// generic frame (so it moves with the heart), of thickness
//   T(phi, z) = MM * (1 - (1 - av)(1 - iv)(1 - thin)),
// av: the atrioventricular groove, a Gaussian band just below the base plane;
// iv: the anterior and inferior interventricular grooves, Gaussians in angle about the RV
//     insertions (phi = pi -/+ the RV half-width), fading over the apical quarter;
// thin: a seeded 5-25 % elsewhere. The RV (checked first) never holds fat.
#include "tagmesh/phantom/LVShape.h"

#include <cstdint>

namespace tagmesh::phantom {

struct EpicardialFat {
  double maxMm = 0;
  double avZ = -2.5, avWidth = 7.5;           ///< mm: AV groove band centre and 1/e half-width
  double grooveAnterior = 0, grooveInferior = 0, grooveWidth = 0; ///< rad
  double thin = 0.15, thinAmplitude = 0.5, thinPhase = 0;        ///< thin * (1 + amp cos(phi - phase))
  double zTop = 6.0;                          ///< mm above the base plane where the AV fat ends
};

/// Seeded layout; rvHalfWidth (rad): the RV crescent's half-width about the septum (phi = pi).
EpicardialFat makeEpicardialFat(double maxMm, double rvHalfWidth, std::uint64_t seed);

/// Fat thickness (mm) at angle phi and height z of the generic frame.
double fatThickness(const EpicardialFat& fat, const LVShape& shape, double phi, double z);

/// Approximate distance (mm) of (r, z) outside spheroid s (level / gradient; negative inside).
double distanceOutside(const Spheroid& s, double r, double z);

/// True when the generic-frame point (r, phi, z) outside the LV lies in the fat layer.
bool inEpicardialFat(const EpicardialFat& fat, const LVShape& shape, double r, double phi, double z);

} // namespace tagmesh::phantom
