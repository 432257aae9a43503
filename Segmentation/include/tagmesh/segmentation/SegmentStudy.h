#pragma once
// The segmentation stage over a whole study: per slice, the tag families (prescribed or
// estimated), a de-tagged image and Gabor responses per frame, LV contours from end-diastole
// through the cycle (each frame seeded by the previous one), and material markers tracked
// from end-diastole. Output in the stage tables' types (patient LPS mm and pixels).
#include "tagmesh/segmentation/ApicalCap.h"
#include "tagmesh/segmentation/ContourTable.h"
#include "tagmesh/segmentation/GaborFilterBank.h"
#include "tagmesh/segmentation/LongAxisBoundary.h"
#include "tagmesh/segmentation/MarkerTable.h"
#include "tagmesh/segmentation/ShortAxisBoundary.h"
#include "tagmesh/segmentation/SliceConfidence.h"
#include "tagmesh/segmentation/SlicePoints.h"
#include "tagmesh/segmentation/Study.h"
#include "tagmesh/segmentation/TagSpectrum.h"

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tagmesh {

/// Tag-line index of the family a contour marker's line does not belong to (docs/formats.md).
constexpr int kNoLine = -100;

struct SegmentationOptions {
  GaborBankOptions gabor;
  TagSpectrumOptions spectrum;
  ShortAxisBoundaryOptions boundary;
  LongAxisBoundaryOptions longAxis;
  double notchWidth = 0.3;                 ///< tag suppression, fraction of the tag frequency
  /// A point in the LV cavity (patient mm), projected on every SA slice; each slice starts in
  /// the blood pool it falls in (or at it, when none was found there). Default automatic.
  std::optional<Eigen::Vector3d> seed;
  /// Points clicked in the cavity of some SA slices (one each), as the seed for their slice.
  std::vector<SlicePoint> points;
  /// Endo/epi contours (patient mm) of some short-axis slices and frames, e.g. drawn by an
  /// expert at end-diastole: kept as drawn at their frames (projected on the slice), the
  /// frames between propagated from them, starting at the drawn frame nearest end-diastole.
  std::vector<ContourPoint> initialContours;
  bool markers = true;
  double localisationSigmaFactor = 0.4;    ///< markers tracked with the bank above, then placed with
                                           ///< this narrower window (less bias from strain); 0 = off
  double latticeMaxRms = 0.25;             ///< at end-diastole the grid markers are their lattice's points
                                           ///< (TagLattice.h) when it fits the crossings within this many
                                           ///< px rms (tags moved since they were laid do not); 0 = off
  double recoveryMove = 0.3;               ///< a lost marker comes back within this fraction of the
                                           ///< tag spacing of where its neighbours carry it
  double coherenceMove = 0.4;              ///< a marker farther than this fraction of the tag spacing
                                           ///< from where its neighbours carry it is lost (0 = off)
  double endocardialMarkerMargin = 0.3;   ///< px: after end-diastole a grid marker nearer the
                                           ///< endocardium than this is not written (more often false
                                           ///< than true there: a crossing in the blood, its tags faded,
                                           ///< placed in the wall); 0 = off
  bool confineToWall = true;               ///< after end-diastole the tag modulation outside the wall is
                                           ///< replaced by its mean inside, for the tracking and the
                                           ///< localisation banks (tags standing still beyond the
                                           ///< epicardium, fading ones in the blood: WallConfinement.h)
  bool carryEndDiastolicEndocardium = true; ///< a tagged SA slice's end-diastolic endocardium is the
                                           ///< next frame's, carried back by the affine map of the grid
                                           ///< markers between them (CarriedContour.h): at end-diastole
                                           ///< the blood is tagged like the wall
  double resumeMove = 0.25;                ///< the first frame after frames left out, a grid marker is
                                           ///< lost beyond this fraction of the tag spacing from where it
                                           ///< waited
  double minWallRatio = 0.75;              ///< a slice whose wall is darker than this fraction of the
                                           ///< study's median wall shows no myocardium (above the base)
  double minWallChangeRatio = 0.8;         ///< a slice whose wall level, as a fraction of its own at
                                           ///< end-diastole, falls under this fraction of the study's
                                           ///< median such change has passed the base (the phantom's
                                           ///< slab half past it shows 0.81 of its wall's level)
  double confirmWallChangeRatio = 0.9;     ///< with three slices or more, the wall/blood ratio above
                                           ///< and the long-axis views' annulus leave a frame out only
                                           ///< when its wall change (as above) is under this too (a
                                           ///< slab a quarter past the base: 0.91 in the phantom)
  double halfPastBaseDarkest = 0.7;        ///< with three slices or more, a run of frames left out
                                           ///< above the base whose darkest wall change is under this
                                           ///< takes in the frames next to it under half way from that
                                           ///< to 1 (HalfPastTheBase.h); 0 turns it off
  double maxLongAxisOffsetMm = 15;         ///< a long-axis plane farther than this from the LV axis
                                           ///< (an RV view) is left out
  double minBloodRatio = 0.7;              ///< a slice whose "pool" is darker than this fraction of the
                                           ///< study's median LV blood shows no LV cavity
  double thinWallRatio = 0.5;              ///< a slice whose wall at end-diastole is thinner than this
                                           ///< fraction of the study's median is searched again, pulled
                                           ///< towards that median (apical slices: the cavity's blurred
                                           ///< edge taken for the epicardium)
  bool apicalCaps = true;                  ///< a slice past the cavity's apex but not the epicardium's
                                           ///< gets its disk of myocardium (ApicalCap.h)
  ApicalCapOptions apicalCap;
};

struct SliceSegmentationReport {
  std::string name;
  SliceRole role = SliceRole::SA;
  std::vector<TagFamily> families;       ///< pixel units
  bool familiesEstimated = false;
  std::vector<double> peakRatios;        ///< spectrum peak strengths when estimated
  Eigen::Vector2d centre = Eigen::Vector2d::Zero(); ///< LV centre at end-diastole, pixels
  int framesWithContours = 0;
  std::map<std::string, int> leftOut;    ///< frames left out, by reason (the slice is unsure there)
  int markersAtEndDiastole = 0;
  std::optional<SliceConfidence> confidence; ///< short-axis slices: how sure the contours are
};

struct StudySegmentation {
  std::vector<ContourPoint> contours;
  std::vector<MarkerPoint> markers;
  std::vector<SliceSegmentationReport> slices;
  int endDiastolicFrame = 0;
  int endSystolicFrame = 0;
};

/// `progress(fraction, what)` is called as slices and frames finish.
StudySegmentation segmentStudy(const Study& study, const SegmentationOptions& options = {},
                               const std::function<void(double, const std::string&)>& progress = {});

/// Tag families of a slice in pixel units from its prescription (mm, degrees), or empty.
std::vector<TagFamily> prescribedTagFamilies(const StudyImage& slice);

} // namespace tagmesh
