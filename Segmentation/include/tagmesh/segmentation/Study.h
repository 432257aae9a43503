#pragma once
// A tMRI study loaded for analysis: its slices with geometry, role and tag prescription, from
// a DICOM folder (any number of series) or a study.json (or a folder holding one).
#include "tagmesh/segmentation/SliceImage.h"
#include "tagmesh/segmentation/StudyManifest.h"

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace tagmesh {

struct StudyImage {
  std::string name;
  SliceRole role = SliceRole::SA;
  bool roleGiven = false;            ///< true when the manifest said so
  SliceImage image;
  double tagSpacingMm = 0;           ///< 0 = unknown (estimated from the image)
  std::vector<double> tagAnglesDeg;  ///< empty = unknown
};

struct Study {
  std::filesystem::path source;
  std::vector<StudyImage> slices;
  int endDiastolicFrame = 0;
  double rrInterval = 0;             ///< ms, 0 = unknown
  /// Series of a DICOM folder not taken as slices, with the reason (a localiser, a series with
  /// another number of frames than the cine's).
  std::vector<std::pair<std::string, std::string>> leftOut;
  int frameCount() const;            ///< frames of the shortest slice
  /// End-systole by timing: the frame nearest 35 % of the RR interval (trigger times), else
  /// frame round(0.35 * frames). Segmentation may refine it by the smallest cavity.
  int endSystolicFrame() const;
};

/// Loads `path`: a study.json, a folder holding one, or a DICOM folder (whose series with
/// another frame count than most are left out, see Study::leftOut). `progress(fraction)`
/// is called while reading. Throws Error naming the file for unreadable or inconsistent input.
Study loadStudy(const std::filesystem::path& path, const std::function<void(double)>& progress = {});

/// A slice whose series name says its role (SeriesRole.h) takes it; of the others,
/// short-axis slices are the largest group with parallel normals (within 20 degrees), the
/// rest long-axis. Roles given by a manifest are kept.
void classifySliceRoles(std::vector<StudyImage>& slices);

} // namespace tagmesh
