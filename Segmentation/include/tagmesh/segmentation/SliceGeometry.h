#pragma once
// Geometry of one 2D image slice in patient LPS millimetres (the DICOM/ITK convention).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <string>

namespace tagmesh {

struct SliceGeometry {
  int columns = 0;             ///< image width (pixels along `rowDirection`)
  int rows = 0;                ///< image height (pixels along `columnDirection`)
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(); ///< centre of pixel (0,0), mm (ImagePositionPatient)
  Eigen::Vector3d rowDirection = Eigen::Vector3d::UnitX();    ///< +column index direction (IOP 1..3)
  Eigen::Vector3d columnDirection = Eigen::Vector3d::UnitY(); ///< +row index direction (IOP 4..6)
  double columnSpacing = 1.0;  ///< mm between columns (PixelSpacing[1])
  double rowSpacing = 1.0;     ///< mm between rows (PixelSpacing[0])
  double thickness = 1.0;      ///< SliceThickness, mm

  Eigen::Vector3d normal() const { return rowDirection.cross(columnDirection); }
  /// One in-plane pixel size for isotropic image steps (the boundary rays): the geometric mean.
  double pixelMm() const { return std::sqrt(columnSpacing * rowSpacing); }
  /// Patient point of pixel coordinates (u = column, v = row; pixel centres at integers).
  Eigen::Vector3d toPatient(double u, double v) const
  {
    return origin + u * columnSpacing * rowDirection + v * rowSpacing * columnDirection;
  }
  /// Pixel coordinates (u, v) and signed distance w (mm) from the slice plane.
  Eigen::Vector3d toPixel(const Eigen::Vector3d& x) const
  {
    const Eigen::Vector3d d = x - origin;
    return {d.dot(rowDirection) / columnSpacing, d.dot(columnDirection) / rowSpacing, d.dot(normal())};
  }
  Eigen::Vector3d center() const { return toPatient(0.5 * (columns - 1), 0.5 * (rows - 1)); }
};

/// Throws Error (naming `what`) unless sizes and spacings are positive and finite and the
/// directions unit and orthogonal within 1e-3 (GDCM's tolerance, as for DICOM orientation strings).
void validateSliceGeometry(const SliceGeometry& g, const std::string& what);

} // namespace tagmesh
