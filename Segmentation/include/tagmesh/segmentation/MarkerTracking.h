#pragma once
// Material markers followed from frame to frame. A tag crossing keeps its tag-line indices,
// so in the next frame it is the crossing Newton reaches from its last position (the phase
// of a tag line is carried by the tissue); a tag line meeting a contour is the crossing of
// the same line with the new contour nearest its last position. A grid marker that cannot
// be followed (no convergence, a jump) is lost, never re-assigned to another line; later
// frames may bring it back at the crossing its neighbours' motion predicts for it (the tags
// fade, the slice leaves the heart for some frames and comes back). One that steps just
// outside the segmented myocardium is kept but hidden for that frame.
#include "tagmesh/segmentation/TagCrossings.h"

#include <string>
#include <vector>

namespace tagmesh {

struct TrackedMarker {
  long id = 0;
  int i = 0, j = 0;          ///< tag-line indices (see docs/formats.md for contour markers)
  std::string kind;          ///< "grid", "endo", "epi"
  int family = -1;           ///< for contour markers: the family of the line
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  Eigen::Vector2d start = Eigen::Vector2d::Zero();    ///< position where it was found (end-diastole)
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero(); ///< last frame-to-frame displacement
  bool alive = true;
  bool visible = true;       ///< inside this frame's myocardium (only visible markers are output)
};

/// Tag-line index of point p for a family whose line through `reference` is line 0
/// (valid at end-diastole, where tags are straight as applied).
int tagLineIndex(const TagFamily& family, const Eigen::Vector2d& reference, const Eigen::Vector2d& p);

/// Grid markers for the end-diastolic crossings of slice `slice`, numbered by their lines of
/// `a` and `b` from `reference`. Crossings that round to the same pair of lines (tags under
/// 3 px apart, the spacing a little off) would share an id: the one nearest its lattice
/// point is kept.
std::vector<TrackedMarker> numberedGridMarkers(const std::vector<Eigen::Vector2d>& crossings, const TagFamily& a,
                                               const TagFamily& b, const Eigen::Vector2d& reference, std::size_t slice);

/// Advances the live grid markers, each Newton search starting from its last position plus
/// its last displacement (the heart moves smoothly), and failing when it moves farther than
/// `maxMove` from that prediction to the frame of `a`/`b` (contours of that frame).
void trackGridMarkers(std::vector<TrackedMarker>& markers, const TagFamilyResponse& a, const TagFamilyResponse& b,
                      const Contour2D& endo, const Contour2D& epi, double maxMove);

/// Loses the live grid markers farther than `maxDeviation` from where their live neighbours'
/// motion carries their start (see recoverGridMarkers; with fewer than two neighbours, its
/// own position): a marker that stepped onto the next crossing while its neighbours did not.
/// Call after trackGridMarkers, before recoverGridMarkers (which may bring it back where it
/// belongs).
void dropIncoherentMarkers(std::vector<TrackedMarker>& markers, double spacing, double maxDeviation);

/// Brings lost grid markers back. Each is predicted at its start carried by the motion of its
/// live neighbours within 2.5 `spacing` (Gaussian weights, sigma = spacing), or at its last
/// position with fewer than two such neighbours, and is taken back where Newton converges
/// within `maxMove` of that prediction, inside the myocardium, on a crossing that no live
/// marker holds (none within half a spacing), and that is its own as counted from its nearest
/// visible live neighbours: the tag lines crossed from each (tagLinesCrossed) must be the
/// difference of their line indices, for the majority of up to three within 2.5 `spacing`
/// (a prediction can lean on markers outside the wall, held by tags that do not move with the
/// heart, and land on the next crossing). Call after trackGridMarkers.
void recoverGridMarkers(std::vector<TrackedMarker>& markers, const TagFamilyResponse& a, const TagFamilyResponse& b,
                        const Contour2D& endo, const Contour2D& epi, double spacing, double maxMove);

/// The id of grid marker (i, j) of the slice with index `slice` (0-based) in its study.
inline long gridMarkerId(std::size_t slice, int i, int j)
{
  return (static_cast<long>(slice) + 1) * 100000L + (i + 50) * 100L + (j + 50);
}

/// Advances the live contour markers of `kind` and `family` to the given crossings.
void trackContourMarkers(std::vector<TrackedMarker>& markers, const std::vector<ContourTagPoint>& crossings,
                         const std::string& kind, int family, double maxMove);

} // namespace tagmesh
