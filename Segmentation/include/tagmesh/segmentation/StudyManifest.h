#pragma once
// study.json: the list of slices of a tMRI study with their role and tag prescription.
// Paths inside are relative to the folder holding study.json. See docs/formats.md.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace tagmesh {

enum class SliceRole { SA, LA };

struct StudySlice {
  std::string name;                 ///< unique, e.g. "SA03"
  SliceRole role = SliceRole::SA;
  std::string file;                 ///< 2D+t NIfTI/MHA, relative to the study folder ("" if none)
  std::string dicom;                ///< DICOM series folder, relative ("" if none)
  int frames = 0;
  std::vector<double> triggerTimes; ///< ms, one per frame (may be empty)
  double tagSpacing = 0;            ///< mm between tag lines; 0 = unknown
  std::vector<double> tagAngles;    ///< degrees from the image row (+u) axis towards +v; one per family
};

struct StudyManifest {
  double rrInterval = 0;            ///< ms; 0 = unknown
  int endDiastolicFrame = 0;
  std::vector<StudySlice> slices;
  /// How the study was made (e.g. the phantom's options), as text key/values.
  std::map<std::string, std::string> generator;
};

const char* toString(SliceRole role);
/// "SA" or "LA"; throws Error naming `what` otherwise.
SliceRole parseSliceRole(const std::string& text, const std::string& what);

/// Reads `path` (a study.json file or a folder holding one); throws Error with the field name.
StudyManifest readStudyManifest(const std::filesystem::path& path);
std::string studyManifestToJson(const StudyManifest& study);
void writeStudyManifest(const StudyManifest& study, const std::filesystem::path& path);

} // namespace tagmesh
