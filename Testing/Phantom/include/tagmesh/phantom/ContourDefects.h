#pragma once
// True contours turned into what experts and other tools hand over, so that the fit can be
// measured against a known surface on realistic input: each slice shifted in its plane (a
// breath-hold of its own), drawing noise, points every 2 px, SA epicardia drawn as a
// free-wall arc and septal points with gaps at the RV insertions, LA contours in pieces
// with a gap near the base, contours starting anywhere along themselves, SA slices dropped.
#include "tagmesh/segmentation/ContourTable.h"
#include "tagmesh/segmentation/StudyManifest.h"

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace tagmesh::phantom {

struct ContourDefectOptions {
  double maxShiftMm = 5;     ///< each slice shifted in its plane by up to this (uniform length, any direction)
  double noisePx = 0.75;     ///< drawing noise, Gaussian sigma per coordinate in the plane, pixels
  double pixelMm = 1.40625;
  double spacingPx = 2;      ///< points resampled this far apart along the contour, pixels
  bool openEpiArcs = true;   ///< SA epicardium: free-wall arc, then septal points, 3-6 mm gaps at both insertions
  bool laGaps = true;        ///< LA epicardium: a 10-30 mm gap in its basal 40 % (endocardium: 5-15 mm, half of them)
  /// LA contours with the gaps of real ones instead (valve, outflow tract, hidden wall):
  /// epicardium 25-40 mm anywhere along one side, half of the time a second one of 20-30 mm in
  /// the basal half of the other; endocardium, half of the time, 10-25 mm in the basal half.
  bool wideLaGaps = false;
  bool cyclicShift = true;   ///< SA contours start anywhere; LA contours run either way and start anywhere
  int dropSlices = 0;        ///< SA slices left out (never the most basal or apical)
  std::uint64_t seed = 1;
};

struct DefectedContours {
  std::vector<ContourPoint> points;                ///< frame as given, pixel coordinates unknown
  std::map<std::string, Eigen::Vector3d> shifts;   ///< slice -> the in-plane shift applied, mm
  std::vector<std::string> dropped;                ///< slices left out
};

/// The defects applied to `truth`'s contours of `frame`; `roles` names each slice's role.
/// The shifts are centred: the common translation that best explains them all (a heart
/// position no slice can tell) is taken out, so that the true surface is where a fit that
/// recovered every shift would lie. Throws Error for a slice without a role.
DefectedContours applyContourDefects(const std::vector<ContourPoint>& truth, int frame,
                                     const std::map<std::string, SliceRole>& roles,
                                     const ContourDefectOptions& options);

} // namespace tagmesh::phantom
