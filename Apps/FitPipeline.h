#pragma once
// The whole method for one frame, shared by `tagmesh fit` and `tagmesh demo`: segmentation
// (or given contours) -> landmarks -> global similarity, LSO, LSD, LSO; the thin-plate-spline
// baseline on the same landmarks; the FEM mesh (tetrahedra, .vtu, .feb) with the material
// markers embedded; every intermediate written into an output stage, and a
// summary (stage times, residuals, quality, and the distance to a true surface when known).
#include "tagmesh/deformation/SurfaceFit.h"
#include "tagmesh/deformation/TetMeshing.h"
#include "tagmesh/landmarks/ApicalRings.h"
#include "tagmesh/landmarks/ExternalContours.h"
#include "tagmesh/landmarks/GuidePoints.h"
#include "tagmesh/landmarks/LandmarkPairing.h"
#include "tagmesh/landmarks/SliceAlignment.h"
#include "tagmesh/segmentation/OutputStage.h"
#include "tagmesh/segmentation/SegmentStudy.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace tagmesh::app {

/// The breath-hold shifts refined against the fit (SliceRealignment.h).
struct SliceRealignmentOptions {
  int maxRounds = 6;        ///< 0: off
  double stopMm = 0.05;     ///< stop once no slice moves farther in a round
  /// Only when the crossings saw misregistration: their rms distance fell by at least this
  /// (a study without breath-hold shifts keeps its fit; its offsets are the model's shape).
  double minCrossingGainMm = 0.5;
  int minPairs = 10;        ///< a slice with fewer cut points paired is not moved
  /// mm a slice may move in all from the crossings' shift (on the defect sweep's subjects at
  /// most 1.1): a model unlike the subject must not drag slices along its own shape.
  double maxMoveMm = 2.0;
};

struct FitRequest {
  std::filesystem::path study;    ///< a study to segment, or empty when `contours` is given
  std::filesystem::path contours; ///< contours.csv (or a mapped table) instead of a study
  ContourColumns columns;         ///< how to read `contours` (default: TagMesh's contours.csv)
  /// `contours` is a guide-point file of the cardiac-modelling tools with this SliceInfo file
  /// (GuidePoints.h); its APEX_POINT becomes a landmark, its MITRAL_VALVE points the base plane.
  std::filesystem::path sliceInfo;
  bool guidePoints = false;
  std::vector<Eigen::Vector3d> valvePoints; ///< base plane through these (3 or more) instead of the LA ends
  std::filesystem::path model;    ///< the generic model
  std::filesystem::path truth;    ///< a true surface to score against, or empty
  std::optional<int> frame;       ///< default: the study's end-diastolic frame (contours: 0)
  bool remeshModel = true;        ///< isotropic remeshing of a model whose mean radius ratio < 0.9
  SegmentationOptions segmentation;
  /// Fit the slices the segmentation is unsure of too (default: they are left out of the
  /// fit and named in the summary and report; the study's tables keep them).
  bool useUnsureSlices = false;
  /// No apex landmark by default: it repeats the tip of the LA curves' samples with the tip's
  /// segmentation error, and pulls the fit beyond the apex (docs/fit.md).
  LandmarkOptions landmarks = [] {
    LandmarkOptions o;
    o.apex = false;
    return o;
  }();
  /// Gaussian width (mm along the contour) of the drawing-noise smoothing of every contour
  /// before alignment and sampling (ContourSmoothing.h); 0: the contours as given.
  double contourSmoothing = 5.0;
  /// Estimate each slice's breath-hold shift from the SA-LA crossings and fit the shifted
  /// contours (SliceAlignment.h); the shifts go into the summary.
  bool sliceCorrection = true;
  SliceAlignmentOptions alignment;
  /// Then, when the crossings saw misregistration, rounds of fit and move.
  SliceRealignmentOptions realignment;
  /// Landmarks held softly by default: LSD and pass 2 weigh each landmark 0.3 against the
  /// shape's 1 per vertex, so that a few millimetres of disagreement between slices (drawing
  /// noise, what the slice correction leaves) bend the surface smoothly instead of into
  /// bumps at the landmarks (docs/fit.md). makeExact() is the paper's interpolation.
  SurfaceFitOptions fit = softLandmarkFit();
  static SurfaceFitOptions softLandmarkFit()
  {
    SurfaceFitOptions o;
    o.lsd.weight = o.pass2.weight = 0.3;
    o.robustRounds = 2; // and a landmark more than 0.5 mm off weighs as one at 0.5 mm (Huber)
    o.huberMm = 0.5;
    return o;
  }
  /// The paper's fit (--exact): landmarks interpolated (weight 100, no robust rounds, a gap's
  /// ends weighed as the rest), contours as given (no smoothing, no slice correction).
  void makeExact()
  {
    fit.lsd.weight = fit.pass2.weight = 100;
    fit.robustRounds = 0;
    landmarks.gapEndWeight = 1;
    contourSmoothing = 0;
    sliceCorrection = false;
  }
  /// Keep the fit below the image's base plane (the long-axis contours' ends; only with
  /// long-axis contours, since without them the base is merely the most basal slice).
  bool baseLimit = true;
  /// Contour attraction also pulls towards apical rings between the last SA slice and the
  /// apex (with long-axis contours), trusted to within ringTolerance mm.
  bool apicalRings = true;
  ApicalRingOptions rings;
  double ringTolerance = 0.5;
  /// mm of each LA epicardial curve's apical tip left out of contour attraction (0: none).
  double epiTipCut = 3.0;
  bool fem = true;                ///< tetrahedra, .vtu, .feb and the markers embedded in them
  /// Leave each SA slice out in turn and measure its contours against that fit, TPS and the
  /// exact fit (CrossValidation.h): `cross_validation` in the summary and the report.
  bool crossValidate = false;
  TetMeshOptions tets;
};

/// Radius-ratio quality of a mesh as the summaries write it: mean, min, p5, median.
nlohmann::json qualityJson(const TriangleMesh& mesh);

/// Runs the request, writing into `stage`; returns the summary (also written as
/// summary.json). `progress(fraction, what)`.
nlohmann::json runFit(const FitRequest& request, OutputStage& stage,
                      const std::function<void(double, const std::string&)>& progress);

} // namespace tagmesh::app
