#pragma once
// Guide-point files of the cardiac-modelling tools: a tab-separated table with the header
// `x y z contour type frameID weight time frame` (patient mm; one row per point, in drawing
// order) and a SliceInfo file giving each image's DICOM geometry, one line per image:
//   NAME  frameID: ID  timeFrame T  ImagePositionPatient X Y Z  ImageOrientationPatient
//   RX RY RZ CX CY CZ  PixelSpacing R C  [SliceThickness S]
// (tab or space separated, keywords in any order). LV contour types become TagMesh's slice
// contours: SAX_/LAX_LV_ENDOCARDIAL -> endo, SAX_/LAX_LV_EPICARDIAL -> epi, and the septal
// points SAX_/LAX_RV_SEPTUM -> epi (the LV epicardium at the septum), joined to the free-wall
// arc in the direction that continues it. APEX_POINT and MITRAL_VALVE rows are kept as
// points. The RV and valve types of biventricular models are counted and left out.
#include "tagmesh/segmentation/ContourTable.h"
#include "tagmesh/segmentation/StudyManifest.h"

#include <Eigen/Core>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace tagmesh {

struct GuidePoints {
  std::vector<ContourPoint> contours;      ///< slice = frameID, frame = the file's time frame
  std::map<std::string, SliceRole> roles;  ///< from the contour types (SAX_ / LAX_)
  std::map<int, std::vector<Eigen::Vector3d>> apex, mitralValve; ///< by time frame
  std::map<std::string, int> leftOut;      ///< contour types not of the LV wall -> rows
  int firstFrame = 0;                      ///< the smallest time frame with LV contours
};

/// Throws Error (one line, naming the file and row) for a missing column, an unknown contour
/// type, a frameID the SliceInfo file does not describe, a point farther from its image's
/// plane than half its slice thickness (8 mm when not given), or LV contours on fewer than
/// 3 images.
GuidePoints readGuidePoints(const std::filesystem::path& file, const std::filesystem::path& sliceInfo);

} // namespace tagmesh
