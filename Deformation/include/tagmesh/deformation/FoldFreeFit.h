#pragma once
// The fit with the fold-free guarantee: the paper's framework interpolates every landmark,
// and inconsistent landmarks (slices shifted by breath-holds, drawing error) make the
// interpolating surface fold. The fit is checked (SurfaceFolds.h) and, when it folds, run
// again with LSD's rotations re-estimated (a model far from the subject's shape is sheared by
// the first estimate), then with the landmarks near the unsound triangles weighed less (the offending ones: the
// rest of the surface keeps to its data), up to localRounds times; if it still folds, with
// all landmarks held more softly against the shape (LSD's and pass 2's weight times the next
// of weightScales), and so on. Softer landmarks also let the surface leave its data: an
// attempt that misses its landmarks by more than maxMeanResidualMm on average (weighted) is
// not sound either (a smooth surface in the wrong place is no better than a folded one).
// Each attempt is recorded.
#include "tagmesh/deformation/SurfaceFit.h"
#include "tagmesh/deformation/SurfaceFolds.h"

#include <string>
#include <vector>

namespace tagmesh {

struct FoldFreeOptions {
  std::vector<double> weightScales = {1.0, 0.3, 0.1}; ///< LSD weight multipliers, tried in order
  double floor = 0.2;                                  ///< radius ratio below which a triangle is a sliver
  double maxMeanResidualMm = 1.0;                      ///< mean landmark residual a sound fit stays within
  int localRounds = 2;     ///< rounds of lowering the landmarks near unsound triangles, per weight
  int localRings = 2;      ///< how near: within this many rings of an unsound triangle's vertices
  double localScale = 0.1; ///< their weight is multiplied by this each round
  int rotationIterations = 2; ///< LSD rotation re-estimations once a fit folds (kept from then on)
};

struct FitAttempt {
  double weight = 0;   ///< LSD and pass-2 landmark weight
  int lowered = 0;     ///< landmarks weighed less for being near unsound triangles
  int rotationIterations = 0; ///< LSD's rotation re-estimations
  SurfaceFolds folds;  ///< of the fitted surface (flips against the aligned model)
  double meanResidual = 0; ///< mm, landmarks to the fitted surface
  bool sound = false;
  std::string problem() const; ///< "" when sound
};

struct FoldFreeFit {
  SurfaceFit fit;                  ///< the first attempt that is sound
  std::vector<FitAttempt> attempts; ///< in order; the last one is `fit`'s
};

/// fitSurface() with the guarantee. Throws Error("fit: no landmark weight tried gives a
/// fold-free surface ...") naming each attempt's problem when none is sound.
FoldFreeFit fitSurfaceFoldFree(const PreparedModel& model, const std::vector<SurfacePoint>& modelLandmarks,
                               const Eigen::MatrixX3d& imageLandmarks, const SurfaceFitOptions& options,
                               const std::optional<Plane>& base, const std::vector<PlaneContours>& contours,
                               const FoldFreeOptions& foldOptions = {});

} // namespace tagmesh
