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
  // The SA stack must stay inside the LV (apex of the default heart is about 94 mm below the base).
  require(8 + (saSlices - 1) * sliceGap <= 90, "--sa-slices/--slice-gap",
          "a stack shorter than the LV (8 mm + (slices-1) x gap <= 90 mm)", 8 + (saSlices - 1) * sliceGap);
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
          {"tags", tags ? "true" : "false"},
          {"slice_thickness_mm", formatNumber(sliceThickness, 4)},
          {"slice_gap_mm", formatNumber(sliceGap, 4)},
          {"pixel_size_mm", formatNumber(pixelSize, 5)},
          {"matrix", std::to_string(matrix)},
          {"rr_interval_ms", formatNumber(rrInterval, 4)},
          {"variation", formatNumber(variation, 4)}};
  if (rows() != matrix) // recorded only when it differs, so that older studies read the same
    m["matrix_rows"] = std::to_string(rows());
  return m;
}

} // namespace tagmesh::phantom
