#include "tagmesh/segmentation/SliceImageIO.h"

#include "ItkImageFiles.h"
#include "tagmesh/segmentation/Error.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <cstdio>
#include <cstdlib>

namespace fs = std::filesystem;

namespace tagmesh {
namespace {

using detail::DicomTags;
using detail::RawImage;

std::string fmt(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  std::string s(buf);
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.')
    s.pop_back();
  return s == "-0" ? "0" : s;
}

void checkFrames(const SliceImage& image, const std::string& what)
{
  validateSliceGeometry(image.geometry, what);
  const std::size_t n = static_cast<std::size_t>(image.geometry.columns) * image.geometry.rows;
  if (image.frames.empty())
    throw Error(what + ": no frames to write");
  if (image.triggerTimes.size() != image.frames.size())
    throw Error(what + ": one trigger time per frame is required");
  for (const auto& f : image.frames)
    if (f.size() != n)
      throw Error(what + ": frame size does not match the slice geometry");
}

RawImage rawFromGeometry(const SliceGeometry& g, std::size_t frames)
{
  RawImage raw;
  raw.size = {static_cast<std::size_t>(g.columns), static_cast<std::size_t>(g.rows), 1, frames};
  const Eigen::Vector3d n = g.normal();
  for (int r = 0; r < 3; ++r) {
    raw.origin[r] = g.origin[r];
    raw.direction[3 * r + 0] = g.rowDirection[r];
    raw.direction[3 * r + 1] = g.columnDirection[r];
    raw.direction[3 * r + 2] = n[r];
  }
  raw.spacing = {g.columnSpacing, g.rowSpacing, g.thickness, 1.0};
  return raw;
}

SliceGeometry geometryFromRaw(const RawImage& raw)
{
  SliceGeometry g;
  g.columns = static_cast<int>(raw.size[0]);
  g.rows = static_cast<int>(raw.size[1]);
  g.origin = {raw.origin[0], raw.origin[1], raw.origin[2]};
  g.rowDirection = {raw.direction[0], raw.direction[3], raw.direction[6]};
  g.columnDirection = {raw.direction[1], raw.direction[4], raw.direction[7]};
  g.columnSpacing = raw.spacing[0];
  g.rowSpacing = raw.spacing[1];
  g.thickness = raw.spacing[2];
  return g;
}

std::string tag(const DicomTags& t, const char* key)
{
  const auto it = t.find(key);
  return it == t.end() ? std::string() : it->second;
}

struct DicomFrame {
  double triggerTime = 0;
  int instance = 0;
  fs::path file;
  SliceGeometry geometry;
  std::vector<std::uint16_t> pixels;
  std::string series;
  std::string description;
  int seriesNumber = 0;
};

DicomFrame readDicomFrame(const fs::path& file)
{
  DicomTags tags;
  RawImage raw = detail::readDicomImage(file.string(), tags);
  if (raw.size[2] != 1)
    throw Error(file.string() + ": multi-frame DICOM is not supported, expected one image per file");
  DicomFrame f;
  f.file = file;
  f.geometry = geometryFromRaw(raw);
  const std::string thick = tag(tags, "0018|0050");
  if (!thick.empty())
    f.geometry.thickness = std::atof(thick.c_str());
  validateSliceGeometry(f.geometry, file.string());
  f.triggerTime = std::atof(tag(tags, "0018|1060").c_str());
  f.instance = std::atoi(tag(tags, "0020|0013").c_str());
  f.series = tag(tags, "0020|000e");
  f.description = tag(tags, "0008|103e");
  f.seriesNumber = std::atoi(tag(tags, "0020|0011").c_str());
  f.pixels = std::move(raw.pixels);
  return f;
}

bool isMetaImage(const fs::path& p)
{
  const std::string e = p.extension().string();
  return e == ".mha" || e == ".mhd";
}

} // namespace

void writeDicomSeries(const SliceImage& image, const DicomIdentity& id, const fs::path& dir)
{
  checkFrames(image, dir.string());
  if (id.studyUid.empty() || id.seriesUid.empty() || id.frameOfReferenceUid.empty())
    throw Error(dir.string() + ": study, series and frame-of-reference UIDs are required");
  std::error_code ec;
  fs::create_directories(dir, ec);
  const SliceGeometry& g = image.geometry;
  for (int k = 0; k < image.frameCount(); ++k) {
    RawImage raw = rawFromGeometry(g, 1);
    raw.pixels = image.frames[k];
    const std::string instance = std::to_string(k + 1);
    const DicomTags tags = {
        {"0008|0016", "1.2.840.10008.5.1.4.1.1.4"}, // MR Image Storage
        {"0008|0018", id.seriesUid + "." + instance},
        {"0008|0020", id.studyDate},
        {"0008|0021", id.studyDate},
        {"0008|0030", "120000"},
        {"0008|0060", "MR"},
        {"0028|0004", "MONOCHROME2"},
        {"0008|0070", "TagMesh"},
        {"0008|1030", id.studyDescription},
        {"0008|103e", id.seriesDescription},
        {"0010|0010", id.patientName},
        {"0010|0020", id.patientId},
        {"0018|0050", fmt(g.thickness)},
        {"0018|1060", fmt(image.triggerTimes[k])},
        {"0018|5100", "HFS"},
        {"0020|000d", id.studyUid},
        {"0020|000e", id.seriesUid},
        {"0020|0011", std::to_string(id.seriesNumber)},
        {"0020|0013", instance},
        {"0020|0052", id.frameOfReferenceUid},
        {"0020|1041", fmt(g.origin.dot(g.normal()))},
    };
    char name[32];
    std::snprintf(name, sizeof name, "IM_%04d.dcm", k + 1);
    detail::writeDicomImage(raw, tags, (dir / name).string());
  }
}

namespace {

// Frames sorted by (TriggerTime, InstanceNumber): two equal neighbours are two files of one image
// (a copy, a second export), which would be taken as two frames of the cycle. Studies without
// TriggerTime (all 0) are told apart, and ordered, by InstanceNumber alone.
void refuseDuplicateFrames(const std::vector<DicomFrame>& frames)
{
  for (std::size_t k = 1; k < frames.size(); ++k) {
    const DicomFrame& a = frames[k - 1];
    const DicomFrame& b = frames[k];
    if (a.triggerTime == b.triggerTime && a.instance == b.instance)
      throw Error(a.file.string() + " and " + b.file.string() + ": the same TriggerTime (0018,1060) " +
                  fmt(a.triggerTime) + " and InstanceNumber (0020,0013) " + std::to_string(a.instance) +
                  " at one slice position of one series, expected one file per frame");
  }
}

// One slice through the cycle from frames of one series at one position.
SliceImage assembleSlice(std::vector<DicomFrame> frames)
{
  const DicomFrame& first = frames.front();
  for (const auto& f : frames) {
    const SliceGeometry& a = first.geometry;
    const SliceGeometry& b = f.geometry;
    if (a.columns != b.columns || a.rows != b.rows)
      throw Error(f.file.string() + ": image size " + std::to_string(b.columns) + "x" + std::to_string(b.rows) +
                  " differs from the rest of the series (" + std::to_string(a.columns) + "x" +
                  std::to_string(a.rows) + ")");
    if ((a.rowDirection - b.rowDirection).norm() > 1e-4 || (a.columnDirection - b.columnDirection).norm() > 1e-4 ||
        std::abs(a.columnSpacing - b.columnSpacing) > 1e-6 || std::abs(a.rowSpacing - b.rowSpacing) > 1e-6)
      throw Error(f.file.string() + ": slice orientation or spacing differs from the rest of the series");
  }
  std::stable_sort(frames.begin(), frames.end(), [](const DicomFrame& a, const DicomFrame& b) {
    return a.triggerTime != b.triggerTime ? a.triggerTime < b.triggerTime : a.instance < b.instance;
  });
  refuseDuplicateFrames(frames);
  SliceImage out;
  out.geometry = first.geometry;
  for (auto& f : frames) {
    out.triggerTimes.push_back(f.triggerTime);
    out.frames.push_back(std::move(f.pixels));
  }
  return out;
}

std::vector<DicomFrame> readDicomFrames(const fs::path& dir, bool recursive)
{
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw Error(dir.string() + ": not a DICOM folder");
  std::vector<fs::path> files;
  if (recursive) {
    for (const auto& e : fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied))
      if (e.is_regular_file())
        files.push_back(e.path());
  } else {
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file())
        files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<DicomFrame> frames;
  for (const auto& f : files) {
    std::string ext = f.extension().string();
    for (char& c : ext)
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (detail::isDicomFile(f.string()))
      frames.push_back(readDicomFrame(f));
    else if (ext == ".dcm" || ext == ".ima")
      throw Error(f.string() + ": not a readable DICOM file (corrupt, truncated or another format)");
  }
  if (frames.empty())
    throw Error(dir.string() + ": no DICOM images found");
  return frames;
}

} // namespace

SliceImage readDicomSeries(const fs::path& dir)
{
  std::vector<DicomFrame> frames = readDicomFrames(dir, false);
  const DicomFrame& first = frames.front();
  for (const auto& f : frames) {
    if (f.series != first.series)
      throw Error(dir.string() + ": holds more than one series (" + first.series + ", " + f.series + ")");
    if ((first.geometry.origin - f.geometry.origin).norm() > 1e-3)
      throw Error(f.file.string() + ": slice position differs from the rest of the series");
  }
  return assembleSlice(std::move(frames));
}

std::vector<NamedSlice> readDicomFolder(const fs::path& dir)
{
  std::vector<DicomFrame> frames = readDicomFrames(dir, true);
  // One image size per series, whatever the positions (a foreign image in a series is an error,
  // not a slice of its own).
  std::map<std::string, const DicomFrame*> firstOfSeries;
  for (const auto& f : frames) {
    const DicomFrame* first = firstOfSeries.emplace(f.series, &f).first->second;
    if (first->geometry.columns != f.geometry.columns || first->geometry.rows != f.geometry.rows)
      throw Error(f.file.string() + ": image size " + std::to_string(f.geometry.columns) + "x" +
                  std::to_string(f.geometry.rows) + " differs from the rest of its series (" +
                  std::to_string(first->geometry.columns) + "x" + std::to_string(first->geometry.rows) + ", " +
                  first->file.filename().string() + ")");
  }
  // Group by series, then by slice position (a multi-slice cine series holds several).
  struct Group {
    std::string series, description;
    int seriesNumber;
    Eigen::Vector3d origin;
    std::vector<DicomFrame> frames;
  };
  std::vector<Group> groups;
  for (auto& f : frames) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
      return g.series == f.series && (g.origin - f.geometry.origin).norm() <= 1e-3;
    });
    if (it == groups.end()) {
      groups.push_back({f.series, f.description, f.seriesNumber, f.geometry.origin, {}});
      it = groups.end() - 1;
    }
    it->frames.push_back(std::move(f));
  }
  std::stable_sort(groups.begin(), groups.end(), [](const Group& a, const Group& b) {
    return a.seriesNumber != b.seriesNumber ? a.seriesNumber < b.seriesNumber : a.series < b.series;
  });
  std::vector<NamedSlice> out;
  for (auto& g : groups) {
    std::string name = g.description.empty() ? "S" + std::to_string(g.seriesNumber) : g.description;
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_')
        c = '_';
    std::string unique = name;
    for (int k = 2; std::any_of(out.begin(), out.end(), [&](const NamedSlice& s) { return s.name == unique; }); ++k)
      unique = name + "_" + std::to_string(k);
    out.push_back({unique, assembleSlice(std::move(g.frames))});
  }
  return out;
}

void writeSliceVolume(const SliceImage& image, const fs::path& path)
{
  checkFrames(image, path.string());
  RawImage raw = rawFromGeometry(image.geometry, image.frames.size());
  raw.origin[3] = image.triggerTimes.front();
  const int n = image.frameCount();
  const double dt = n > 1 ? (image.triggerTimes.back() - image.triggerTimes.front()) / (n - 1) : 1.0;
  raw.spacing[3] = dt > 0 ? dt : 1.0;
  for (const auto& f : image.frames)
    raw.pixels.insert(raw.pixels.end(), f.begin(), f.end());
  detail::writeVolumeImage(raw, path.string(), isMetaImage(path));
}

SliceImage readSliceVolume(const fs::path& path)
{
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw Error(path.string() + ": no such image file");
  const RawImage raw = detail::readVolumeImage(path.string(), isMetaImage(path));
  if (raw.size[2] != 1)
    throw Error(path.string() + ": expected one 2D slice through time (x, y, 1, t), found " +
                std::to_string(raw.size[2]) + " slices");
  SliceImage out;
  out.geometry = geometryFromRaw(raw);
  validateSliceGeometry(out.geometry, path.string());
  const std::size_t n = raw.size[0] * raw.size[1];
  for (std::size_t k = 0; k < raw.size[3]; ++k) {
    out.frames.emplace_back(raw.pixels.begin() + k * n, raw.pixels.begin() + (k + 1) * n);
    out.triggerTimes.push_back(raw.origin[3] + k * raw.spacing[3]);
  }
  return out;
}

} // namespace tagmesh
