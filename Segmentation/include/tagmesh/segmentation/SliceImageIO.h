#pragma once
// Reading and writing slice images with their 3D geometry: one DICOM series per slice
// (one MR image file per frame) or one 2D+t NIfTI/MHA file. No ITK types leak out.
#include "tagmesh/segmentation/SliceImage.h"

#include <filesystem>
#include <string>
#include <vector>

namespace tagmesh {

/// Identity written into every file of a DICOM series. UIDs are given by the caller so that
/// the output is deterministic; SOP instance UIDs are `seriesUid + "." + instanceNumber`.
struct DicomIdentity {
  std::string patientName = "TagMesh^Phantom";
  std::string patientId = "TAGMESH";
  std::string studyUid;
  std::string seriesUid;
  std::string frameOfReferenceUid;
  std::string studyDescription = "Tagged cardiac MRI";
  std::string seriesDescription;
  std::string studyDate = "20260101";
  int seriesNumber = 1;
};

/// Writes `image` as `dir/IM_0001.dcm ...` (MR Image Storage, one file per frame, with
/// ImagePositionPatient, ImageOrientationPatient, PixelSpacing, SliceThickness, TriggerTime).
void writeDicomSeries(const SliceImage& image, const DicomIdentity& id, const std::filesystem::path& dir);

/// Reads every DICOM file in `dir` as one slice series, frames ordered by TriggerTime, then
/// InstanceNumber. Throws Error for no images, mixed series or sizes, missing geometry, two
/// files of one frame (the same TriggerTime and InstanceNumber).
SliceImage readDicomSeries(const std::filesystem::path& dir);

struct NamedSlice {
  std::string name; ///< SeriesDescription (made file-name safe and unique), else "S<SeriesNumber>"
  SliceImage image;
};

/// Reads every DICOM file under `dir` (recursively) and groups them into slices by
/// SeriesInstanceUID and ImagePositionPatient; frames ordered by TriggerTime, then
/// InstanceNumber; slices in SeriesNumber order. Throws Error for no images, mixed sizes
/// within a series, missing geometry or two files of one frame, naming the file.
std::vector<NamedSlice> readDicomFolder(const std::filesystem::path& dir);

/// Writes a 2D+t image (x, y, 1 slice, t) as NIfTI (.nii, .nii.gz) or MetaImage (.mha);
/// the time axis has spacing = frame interval and origin = first trigger time (ms).
void writeSliceVolume(const SliceImage& image, const std::filesystem::path& path);
SliceImage readSliceVolume(const std::filesystem::path& path);

} // namespace tagmesh
