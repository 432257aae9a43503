#include "tagmesh/segmentation/StudyManifest.h"

#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/OutputStage.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>

namespace fs = std::filesystem;
using nlohmann::json;

namespace tagmesh {

const char* toString(SliceRole role) { return role == SliceRole::SA ? "SA" : "LA"; }

SliceRole parseSliceRole(const std::string& text, const std::string& what)
{
  if (text == "SA")
    return SliceRole::SA;
  if (text == "LA")
    return SliceRole::LA;
  throw Error(what + ": role must be \"SA\" or \"LA\", found \"" + text + "\"");
}

namespace {

template <typename T>
T field(const json& j, const char* key, const std::string& where, T fallback, bool required)
{
  if (!j.contains(key)) {
    if (required)
      throw Error(where + ": missing field \"" + key + "\"");
    return fallback;
  }
  try {
    return j.at(key).get<T>();
  } catch (const json::exception&) {
    throw Error(where + ": field \"" + key + "\" has the wrong type");
  }
}

// A whole number: JSON has one number type, and converting a double out of int's range is
// undefined, so the range is checked on the double before it becomes an int.
int wholeNumberField(const json& j, const char* key, const std::string& where, int fallback)
{
  if (!j.contains(key))
    return fallback;
  const json& v = j.at(key);
  if (!v.is_number())
    throw Error(where + ": field \"" + key + "\" has the wrong type");
  const double d = v.get<double>();
  if (d != std::floor(d) || d < std::numeric_limits<int>::min() || d > std::numeric_limits<int>::max())
    throw Error(where + ": field \"" + key + "\" must be a whole number, found " + v.dump());
  return static_cast<int>(d);
}

// A manifest comes from elsewhere (a shared or downloaded study): its image paths stay inside the
// folder holding it, so that a study.json cannot make TagMesh read any file of the machine (and
// report on it). Judged on the text, lexically: a study folder may hold symbolic links to where
// its images are stored, and what a link points to is the folder owner's choice.
void refuseOutsideStudy(const std::string& value, const char* key, const std::string& where, const fs::path& dir)
{
  const fs::path p(value);
  const std::string folder = (dir.empty() ? fs::path(".") : dir).string();
  if (p.is_absolute())
    throw Error(where + ": field \"" + key + "\" is the absolute path \"" + value +
                "\", expected a path relative to the folder of study.json (" + folder + ")");
  const fs::path normal = p.lexically_normal();
  if (!normal.empty() && *normal.begin() == "..")
    throw Error(where + ": field \"" + key + "\" is \"" + value + "\", which leads outside the folder of study.json (" +
                folder + "), expected a path inside it");
}

} // namespace

StudyManifest readStudyManifest(const fs::path& pathIn)
{
  std::error_code ec;
  fs::path path = pathIn;
  if (fs::is_directory(path, ec))
    path /= "study.json";
  if (!fs::is_regular_file(path, ec))
    throw Error(path.string() + ": no such study manifest");
  std::ifstream in(path);
  json j;
  try {
    in >> j;
  } catch (const json::exception& e) {
    throw Error(path.string() + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  const std::string where = path.string();
  if (!j.is_object())
    throw Error(where + ": expected a JSON object");
  if (j.contains("format") && j["format"] != "tagmesh-study")
    throw Error(where + ": field \"format\" is " + j["format"].dump() + ", expected \"tagmesh-study\"");
  StudyManifest s;
  s.rrInterval = field<double>(j, "rr_interval_ms", where, 0.0, false);
  s.endDiastolicFrame = wholeNumberField(j, "end_diastolic_frame", where, 0);
  if (!j.contains("slices") || !j["slices"].is_array() || j["slices"].empty())
    throw Error(where + ": field \"slices\" must be a non-empty array");
  const fs::path dir = path.parent_path();
  for (std::size_t i = 0; i < j["slices"].size(); ++i) {
    const json& js = j["slices"][i];
    const std::string w = where + ": slices[" + std::to_string(i) + "]";
    if (!js.is_object())
      throw Error(w + ": expected an object");
    StudySlice sl;
    sl.name = field<std::string>(js, "name", w, "", true);
    // Names become file names of the outputs (slices/<name>_fNN.png): no folders, no "..".
    if (sl.name.empty() || sl.name == "." || sl.name == ".." ||
        sl.name.find_first_of("/\\") != std::string::npos || sl.name.find('\0') != std::string::npos)
      throw Error(w + ": name \"" + sl.name + "\" is not a plain file name (expected letters, digits, - or _)");
    sl.role = parseSliceRole(field<std::string>(js, "role", w, "", true), w);
    sl.file = field<std::string>(js, "file", w, "", false);
    sl.dicom = field<std::string>(js, "dicom", w, "", false);
    if (sl.file.empty() && sl.dicom.empty())
      throw Error(w + ": needs \"file\" (NIfTI/MHA) or \"dicom\" (folder)");
    refuseOutsideStudy(sl.file, "file", w, dir);
    refuseOutsideStudy(sl.dicom, "dicom", w, dir);
    if (!sl.file.empty() && !fs::exists(dir / sl.file, ec))
      throw Error(w + ": file " + (dir / sl.file).string() + " does not exist");
    if (!sl.dicom.empty() && !fs::is_directory(dir / sl.dicom, ec))
      throw Error(w + ": DICOM folder " + (dir / sl.dicom).string() + " does not exist");
    sl.frames = wholeNumberField(js, "frames", w, 0);
    sl.triggerTimes = field<std::vector<double>>(js, "trigger_times_ms", w, {}, false);
    sl.tagSpacing = field<double>(js, "tag_spacing_mm", w, 0.0, false);
    sl.tagAngles = field<std::vector<double>>(js, "tag_angles_deg", w, {}, false);
    if (sl.frames < 0 || sl.tagSpacing < 0)
      throw Error(w + ": frames and tag_spacing_mm must not be negative");
    if (!sl.triggerTimes.empty() && sl.frames && static_cast<int>(sl.triggerTimes.size()) != sl.frames)
      throw Error(w + ": trigger_times_ms must have one entry per frame");
    for (const auto& other : s.slices)
      if (other.name == sl.name)
        throw Error(w + ": duplicate slice name \"" + sl.name + "\"");
    s.slices.push_back(std::move(sl));
  }
  if (j.contains("generator") && j["generator"].is_object())
    for (auto it = j["generator"].begin(); it != j["generator"].end(); ++it)
      s.generator[it.key()] = it.value().is_string() ? it.value().get<std::string>() : it.value().dump();
  return s;
}

std::string studyManifestToJson(const StudyManifest& s)
{
  json j;
  j["format"] = "tagmesh-study";
  j["version"] = 1;
  j["coordinates"] = "patient LPS, mm";
  j["rr_interval_ms"] = s.rrInterval;
  j["end_diastolic_frame"] = s.endDiastolicFrame;
  json slices = json::array();
  for (const auto& sl : s.slices) {
    json js;
    js["name"] = sl.name;
    js["role"] = toString(sl.role);
    if (!sl.file.empty())
      js["file"] = sl.file;
    if (!sl.dicom.empty())
      js["dicom"] = sl.dicom;
    js["frames"] = sl.frames;
    if (!sl.triggerTimes.empty())
      js["trigger_times_ms"] = sl.triggerTimes;
    if (sl.tagSpacing > 0)
      js["tag_spacing_mm"] = sl.tagSpacing;
    if (!sl.tagAngles.empty())
      js["tag_angles_deg"] = sl.tagAngles;
    slices.push_back(js);
  }
  j["slices"] = slices;
  if (!s.generator.empty())
    j["generator"] = s.generator;
  return j.dump(2) + "\n";
}

void writeStudyManifest(const StudyManifest& s, const fs::path& path)
{
  writeFileAtomically(path, studyManifestToJson(s));
}

} // namespace tagmesh
