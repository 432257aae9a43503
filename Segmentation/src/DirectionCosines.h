#pragma once
// Private to the Segmentation module. Plain types only: ItkImageFiles.cxx (ITK's bundled Eigen)
// checks DICOM orientation strings with it, SliceGeometry.cxx (system Eigen) the geometry of
// every slice, so both refuse by the same rule.
#include <string>

namespace tagmesh::detail {

/// GDCM's own tolerance: beyond it GDCM replaces the orientation by the identity (with a warning
/// only), and a scanner's rounded cosines stay well inside it.
constexpr double kDirectionCosineTolerance = 1e-3;

/// Empty when `row` and `column` are unit vectors and orthogonal within the tolerance; otherwise
/// what is wrong, e.g. "|row| 0, |column| 0, row.column 0, expected 1, 1, 0 within 0.001".
std::string directionCosinesFault(const double row[3], const double column[3]);

} // namespace tagmesh::detail
