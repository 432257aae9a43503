#pragma once
// Papillary muscles and trabeculae (`--papillary`): myocardium-signal structures inside the
// LV cavity, attached to the endocardium and moving with it. The true endocardium stays the
// smooth wall outside them (what an expert draws), so they change the images, not the truth.
//
// They live in wall coordinates of the end-diastolic material: angle phi and height z of the
// generic frame, arc length s = R phi along the ED endocardium (radius R) and depth d below
// it. At time t the endocardium at (phi, z) has shortened circumferentially by k = R(t) / R;
// a structure's depth grows by 1 / k, so its cross-section keeps its area (it thickens as
// the wall contracts) and its tags move with it.
#include "tagmesh/phantom/SubjectHeart.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace tagmesh::phantom {

/// An ellipsoid along the wall: cross-section radius `radius` sqrt(1 - u^2), u = (z - zCentre) / zHalf,
/// centred 0.6 cross-section radii below the endocardium (so it stays attached to the wall).
struct PapillaryMuscle {
  double phi = 0, zCentre = 0, zHalf = 0, radius = 0; ///< rad, mm (generic frame)
};

/// A ridge on the endocardium: depth `depth` sin(pi (z - zLow) / (zHigh - zLow)) (1 - (s / halfWidth)^2),
/// its line at angle phi + twist (z - zLow).
struct Trabecula {
  double phi = 0, twist = 0, zLow = 0, zHigh = 0, depth = 0, halfWidth = 0; ///< rad, rad/mm, mm
};

struct CavityStructures {
  std::vector<PapillaryMuscle> muscles;  ///< anterolateral, posteromedial
  std::vector<Trabecula> trabeculae;
};

/// Seeded layout for `shape` (septum at phi = pi, the anterior wall at about -90 degrees).
CavityStructures makeCavityStructures(const LVShape& shape, std::uint64_t seed);

/// Wall coordinates of a cavity point whose LV-map material position is q (subject frame, ED).
struct WallPoint {
  double phi = 0, z = 0; ///< generic frame
  double radius = 0;     ///< ED endocardial radius at (phi, z), subject frame: arc = radius * dphi
  double depth = 0;      ///< material depth below the endocardium, mm at ED
};
WallPoint wallPoint(const SubjectHeart& h, const Eigen::Vector3d& q, double c);

/// Subject-frame ED position of the structure material at w (for its tags); zSubject: q.z().
Eigen::Vector3d wallPointAtED(const WallPoint& w, double zSubject);

bool inCavityStructure(const CavityStructures& s, const WallPoint& w);

} // namespace tagmesh::phantom
