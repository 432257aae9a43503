#pragma once
// Writes a whole synthetic tMRI study with its ground truth (see docs/phantom.md):
//   study.json, dicom/<slice>/IM_nnnn.dcm, nifti/<slice>.nii.gz,
//   truth/contours.csv, truth/markers.csv, truth/surface_fNN.vtp, truth/subject.json
// All files appear together or not at all (OutputStage).
#include "tagmesh/phantom/PhantomOptions.h"
#include "tagmesh/phantom/SubjectHeart.h"

#include <filesystem>
#include <functional>
#include <string>

namespace tagmesh::phantom {

struct PhantomSummary {
  int slices = 0;
  int frames = 0;
  int markers = 0;                 ///< marker rows over all frames
  double myocardialVolumeMl = 0;   ///< true surface at end-diastole
  double edCavityMl = 0, esCavityMl = 0, ejectionFraction = 0;
  double seconds = 0;
};

using Progress = std::function<void(const std::string& stage, double fraction)>;

/// The subject of these options: SubjectHeart::make, then the small heart and the base descent.
SubjectHeart makeSubject(const PhantomOptions& options);

PhantomSummary writePhantomStudy(const PhantomOptions& options, const std::filesystem::path& outDir,
                                 const Progress& progress = {});

} // namespace tagmesh::phantom
