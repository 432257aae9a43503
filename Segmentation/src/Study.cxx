#include "tagmesh/segmentation/Study.h"

#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/SeriesRole.h"
#include "tagmesh/segmentation/SliceImageIO.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace fs = std::filesystem;

namespace tagmesh {

int Study::frameCount() const
{
  int n = slices.empty() ? 0 : slices.front().image.frameCount();
  for (const auto& s : slices)
    n = std::min(n, s.image.frameCount());
  return n;
}

int Study::endSystolicFrame() const
{
  const int n = frameCount();
  if (n <= 1)
    return 0;
  // End-systole falls at about 35 % of the RR interval in a normal heart.
  const auto& t = slices.front().image.triggerTimes;
  const double rr = rrInterval > 0 ? rrInterval : (t.size() > 1 ? t.back() + (t.back() - t.front()) / (t.size() - 1) : 0);
  if (rr <= 0 || static_cast<int>(t.size()) < n)
    return std::min(n - 1, static_cast<int>(std::lround(0.35 * n)));
  int best = 0;
  for (int f = 0; f < n; ++f)
    if (std::abs(t[f] - 0.35 * rr) < std::abs(t[best] - 0.35 * rr))
      best = f;
  return best;
}

void classifySliceRoles(std::vector<StudyImage>& slices)
{
  const std::size_t n = slices.size();
  const double cosTol = std::cos(20.0 * M_PI / 180.0);
  std::size_t bestSeed = 0, bestCount = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t count = 0;
    for (std::size_t j = 0; j < n; ++j)
      count += std::abs(slices[i].image.geometry.normal().dot(slices[j].image.geometry.normal())) >= cosTol;
    if (count > bestCount) {
      bestCount = count;
      bestSeed = i;
    }
  }
  for (auto& s : slices)
    if (!s.roleGiven) {
      const std::optional<SliceRole> named = roleFromSeriesName(s.name);
      s.role = named ? *named
               : std::abs(s.image.geometry.normal().dot(slices[bestSeed].image.geometry.normal())) >= cosTol
                   ? SliceRole::SA
                   : SliceRole::LA;
    }
}

namespace {

// The cine's frame count: the count most series share (ties: the larger count).
int mostCommonFrameCount(const std::vector<NamedSlice>& series)
{
  std::map<int, int> count;
  for (const auto& s : series)
    ++count[s.image.frameCount()];
  int best = 0, bestCount = 0;
  for (const auto& [frames, n] : count)
    if (n >= bestCount) {
      best = frames;
      bestCount = n;
    }
  return best;
}

} // namespace

Study loadStudy(const fs::path& path, const std::function<void(double)>& progress)
{
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw Error(path.string() + ": no such study (expected a DICOM folder, a study.json or a folder holding one)");
  Study study;
  study.source = path;
  const bool manifest = fs::is_regular_file(path, ec) || fs::is_regular_file(path / "study.json", ec);
  if (manifest) {
    const StudyManifest m = readStudyManifest(path);
    const fs::path dir = fs::is_directory(path, ec) ? path : path.parent_path();
    study.endDiastolicFrame = m.endDiastolicFrame;
    study.rrInterval = m.rrInterval;
    for (std::size_t i = 0; i < m.slices.size(); ++i) {
      const StudySlice& sl = m.slices[i];
      if (progress)
        progress(static_cast<double>(i) / m.slices.size());
      StudyImage s;
      s.name = sl.name;
      s.role = sl.role;
      s.roleGiven = true;
      s.image = !sl.file.empty() ? readSliceVolume(dir / sl.file) : readDicomSeries(dir / sl.dicom);
      s.tagSpacingMm = sl.tagSpacing;
      s.tagAnglesDeg = sl.tagAngles;
      if (sl.frames && s.image.frameCount() != sl.frames)
        throw Error((dir / (sl.file.empty() ? sl.dicom : sl.file)).string() + ": has " +
                    std::to_string(s.image.frameCount()) + " frames, study.json says " + std::to_string(sl.frames));
      study.slices.push_back(std::move(s));
    }
  } else {
    if (!fs::is_directory(path, ec))
      throw Error(path.string() + ": not a study (expected a DICOM folder, a study.json or a folder holding one)");
    std::vector<NamedSlice> series = readDicomFolder(path);
    const int frames = mostCommonFrameCount(series);
    for (auto& ns : series) {
      if (ns.image.frameCount() != frames) {
        study.leftOut.emplace_back(ns.name, std::to_string(ns.image.frameCount()) + " frames where the study's cine has " +
                                                std::to_string(frames) + " (a localiser or another sequence)");
        continue;
      }
      StudyImage s;
      s.name = ns.name;
      s.image = std::move(ns.image);
      study.slices.push_back(std::move(s));
    }
    classifySliceRoles(study.slices);
  }
  if (study.slices.empty())
    throw Error(path.string() + ": the study has no slices");
  if (study.endDiastolicFrame < 0 || study.endDiastolicFrame >= study.frameCount())
    throw Error(path.string() + ": end-diastolic frame " + std::to_string(study.endDiastolicFrame) +
                " is not one of the " + std::to_string(study.frameCount()) + " frames");
  if (progress)
    progress(1.0);
  return study;
}

} // namespace tagmesh
