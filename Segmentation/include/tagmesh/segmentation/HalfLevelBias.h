#pragma once
// The half-level endocardium's bias from the filters it is found through. The smoothing
// spreads the blood into a thin wall and the wall into a small cavity, so the levels either
// side of the endocardium, and with them its half-level crossing, move by up to a quarter of
// a pixel, inwards or outwards with the cavity's size and the wall's thickness in pixels.
// Drawn from the contours found and put through the same filters, a model of the wall shows
// how far: the model whose image the search sees as it saw the real one has the endocardium
// sought. Tags are not drawn: where the de-tagging leaves them at the edges they move the
// crossing as much again (HalfLevelBiasTest), so tagged images are not corrected.
#include "tagmesh/segmentation/FloatImage.h"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace tagmesh {

/// One slice frame's wall, on rays from `centre` evenly round the full circle from
/// `startAngleDeg` (from +u towards +v): per ray the endo- and epicardial radii (px) and the
/// wall's and the outside's levels; the blood's level inside.
struct WallModel {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double startAngleDeg = 0;
  std::vector<double> endo, epi, wall, outside;
  double blood = 0;
};

/// The model drawn on `columns` x `rows` pixels, pixel (0, 0) at `origin` in the model's
/// frame; each pixel the mean over 3 x 3 points of its area (partial volume).
FloatImage drawWallModel(const WallModel& model, int columns, int rows, const Eigen::Vector2d& origin);

/// The half-level endocardium found `measured` samples (`dr` px) out along each of the
/// model's rays, less its bias through `filters` (what the image went through before the
/// search): the endocardium of the model (`seen`, with the wall levels the search took)
/// whose image, filtered and searched as HalfLevelEdge.h does with `window` and `minGap`,
/// shows the endocardium and wall levels the real one showed, found in `rounds` rounds.
std::vector<double> lessHalfLevelBias(const std::vector<double>& measured, const WallModel& seen,
                                      const std::function<FloatImage(const FloatImage&)>& filters,
                                      const std::vector<int>& window, double dr, double minGap, int rounds = 3);

} // namespace tagmesh
