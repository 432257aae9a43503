#pragma once
// At end-diastole the tags are the planes as applied, straight and evenly spaced, and their
// crossings in a slice a lattice: an affine image of the two families' line indices. Fitted
// to all of a slice's crossings, the lattice places each one to a hundredth of a pixel, where
// Newton on the Gabor phase alone errs by a tenth, and by a tenth more outwards at the wall's
// edges (the window reaching over the blood). Which crossings lie in the wall is then a
// question of the contours alone: a blood crossing taken for the wall's at end-diastole is
// tracked, and counted, in every frame after.
#include "tagmesh/segmentation/Contour2D.h"
#include "tagmesh/segmentation/GaborFilterBank.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace tagmesh {

struct TagLattice {
  Eigen::Matrix<double, 2, 3> map = Eigen::Matrix<double, 2, 3>::Zero(); ///< (i, j, 1) to pixels
  double rms = 0;  ///< the fitted crossings' distance to their lattice points, px
  int count = 0;   ///< crossings fitted
  Eigen::Vector2d at(int i, int j) const { return map * Eigen::Vector3d(i, j, 1); }
};

/// The lattice fitted to `crossings` numbered by the lines of `a` and `b` they lie on, with
/// the crossings over 3 times the first fit's rms residual (and 0.3 px) off it left out of the
/// second; nothing with fewer than 6 crossings kept, or under 90 % of them, or a residual
/// over `maxRms` px, or (30 crossings or more) one that a cubic map brings under 0.7 of
/// itself: tags bent since they were laid.
std::optional<TagLattice> fitTagLattice(const std::vector<Eigen::Vector2d>& crossings, const TagFamily& a,
                                        const TagFamily& b, double maxRms = 0.25);

/// The lattice's points inside the myocardium where both families' magnitude is at least
/// `minMagnitudeFraction` of its myocardial median (as detectTagCrossings keeps crossings).
std::vector<Eigen::Vector2d> latticeCrossings(const TagLattice& lattice, const TagFamilyResponse& a,
                                              const TagFamilyResponse& b, const Contour2D& endo, const Contour2D& epi,
                                              double minMagnitudeFraction = 0.3);

} // namespace tagmesh
