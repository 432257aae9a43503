#include "tagmesh/phantom/PhantomOptions.h"

#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"

#include <cmath>

namespace tagmesh::phantom {
namespace {

void require(bool ok, const std::string& option, const std::string& expected, double value)
{
  if (!ok)
    throw Error("option " + option + ": expected " + expected + ", found " + formatNumber(value, 3));
}

} // namespace

void PhantomOptions::validate() const
{
  auto finite = [](double v) { return std::isfinite(v); };
  require(finite(snr) && snr > 0, "--snr", "a positive number", snr);
  require(finite(tagSpacing) && tagSpacing >= 2 && tagSpacing <= 30, "--tag-spacing", "2 to 30 mm", tagSpacing);
  require(finite(tagAngle) && tagAngle >= -180 && tagAngle <= 180, "--tag-angle", "-180 to 180 degrees", tagAngle);
  require(saSlices >= 1 && saSlices <= 40, "--sa-slices", "1 to 40", saSlices);
  require(laSlices >= 0 && laSlices <= 12, "--la-slices", "0 to 12", laSlices);
  require(frames >= 1 && frames <= 100, "--frames", "1 to 100", frames);
  require(finite(sliceThickness) && sliceThickness > 0 && sliceThickness <= 20, "--slice-thickness", "0 to 20 mm",
          sliceThickness);
  require(finite(sliceGap) && sliceGap > 0 && sliceGap <= 30, "--slice-gap", "0 to 30 mm", sliceGap);
  require(finite(pixelSize) && pixelSize >= 0.5 && pixelSize <= 4, "--pixel-size", "0.5 to 4 mm", pixelSize);
  require(matrix >= 32 && matrix <= 512, "--matrix", "32 to 512 pixels", matrix);
  require(matrixRows == 0 || (matrixRows >= 32 && matrixRows <= 512), "--matrix", "32 to 512 rows", matrixRows);
  require(finite(rrInterval) && rrInterval >= 300 && rrInterval <= 2000, "--rr", "300 to 2000 ms", rrInterval);
  require(finite(variation) && variation >= 0 && variation <= 2, "--variation", "0 to 2", variation);
  require(finite(misregistration) && misregistration >= 0 && misregistration <= 20, "--misregistration",
          "0 to 20 mm", misregistration);
  require(finite(coilBias) && coilBias >= 0 && coilBias <= 0.9, "--coil-bias", "a fraction 0 to 0.9", coilBias);
  require(finite(epicardialFat) && epicardialFat >= 0 && epicardialFat <= 15, "--epicardial-fat", "0 to 15 mm",
          epicardialFat);
  require(bloodWashoutFrames >= 0 && bloodWashoutFrames <= 100, "--blood-washout-frames", "0 to 100 frames",
          bloodWashoutFrames);
  if (baseDescent)
    require(finite(*baseDescent) && *baseDescent >= 0 && *baseDescent <= 25, "--base-descent", "0 to 25 mm",
            *baseDescent);
  // The apex of the default heart is about 94 mm below the base: slices past it show no LV (no
  // truth contours there), as a stack planned beyond the apex does; at most 36 mm past.
  require(8 + (saSlices - 1) * sliceGap <= 130, "--sa-slices/--slice-gap",
          "a stack at most 130 mm long (8 mm + (slices-1) x gap)", 8 + (saSlices - 1) * sliceGap);
}

std::map<std::string, std::string> PhantomOptions::toMap() const
{
  std::map<std::string, std::string> m = {{"seed", std::to_string(seed)},
          {"snr", formatNumber(snr, 4)},
          {"tag_spacing_mm", formatNumber(tagSpacing, 4)},
          {"tag_angle_deg", formatNumber(tagAngle, 4)},
          {"sa_slices", std::to_string(saSlices)},
          {"la_slices", std::to_string(laSlices)},
          {"frames", std::to_string(frames)},
          {"tags", tagged() ? "true" : "false"},
          {"slice_thickness_mm", formatNumber(sliceThickness, 4)},
          {"slice_gap_mm", formatNumber(sliceGap, 4)},
          {"pixel_size_mm", formatNumber(pixelSize, 5)},
          {"matrix", std::to_string(matrix)},
          {"rr_interval_ms", formatNumber(rrInterval, 4)},
          {"variation", formatNumber(variation, 4)}};
  if (refinedSlab)
    m["slab_profile"] = slabProfileName(true);
  // Realism keys only when on, so that the plain phantom's study.json stays as it was.
  if (rows() != matrix)
    m["matrix_rows"] = std::to_string(rows());
  if (misregistration > 0)
    m["misregistration_mm"] = formatNumber(misregistration, 4);
  if (coilBias > 0)
    m["coil_bias"] = formatNumber(coilBias, 4);
  if (papillary)
    m["papillary"] = "true";
  if (epicardialFat > 0)
    m["epicardial_fat_mm"] = formatNumber(epicardialFat, 4);
  if (contrast != Contrast::Tagged)
    m["contrast"] = contrastName(contrast);
  if (smallHeart)
    m["small_heart"] = "true";
  if (bloodWashoutFrames > 0)
    m["blood_washout_frames"] = std::to_string(bloodWashoutFrames);
  if (baseDescent)
    m["base_descent_mm"] = formatNumber(*baseDescent, 4);
  return m;
}

void applyRealismHigh(PhantomOptions& o, const std::function<bool(const std::string& flag)>& given)
{
  auto set = [&](const char* flag, auto& field, auto value) {
    if (!given || !given(flag))
      field = value;
  };
  set("--misregistration", o.misregistration, 5.0);
  set("--coil-bias", o.coilBias, 0.4);
  set("--papillary", o.papillary, true);
  set("--epicardial-fat", o.epicardialFat, 6.0);
  set("--small-heart", o.smallHeart, true);
  set("--blood-washout-frames", o.bloodWashoutFrames, 3);
  set("--base-descent", o.baseDescent, std::optional<double>(10.0));
}

std::string contrastName(Contrast c) { return c == Contrast::Cine ? "cine" : "tagged"; }

Contrast parseContrast(const std::string& text)
{
  if (text == "tagged")
    return Contrast::Tagged;
  if (text == "cine")
    return Contrast::Cine;
  throw Error("option --contrast: expected tagged or cine, found " + text);
}

std::string slabProfileName(bool refined) { return refined ? "refined" : "quarters"; }

bool parseSlabProfile(const std::string& text)
{
  if (text == "refined" || text == "quarters")
    return text == "refined";
  throw Error("option --slab-profile: expected refined or quarters, found " + text);
}

} // namespace tagmesh::phantom
