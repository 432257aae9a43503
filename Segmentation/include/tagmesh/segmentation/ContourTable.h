#pragma once
// contours.csv: slice,frame,label,index,x,y,z[,u,v] (patient LPS mm; u,v pixel column,row).
#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace tagmesh {

struct ContourPoint {
  std::string slice;   ///< slice name from study.json
  int frame = 0;
  std::string label;   ///< "endo" or "epi"
  int index = 0;       ///< order along the contour
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  double u = -1, v = -1; ///< pixel coordinates, negative when unknown
  double weight = 1;     ///< how much the fit trusts this point, relative (column `weight`, optional)
  bool hasPixel() const { return u >= 0 && v >= 0; }
};

std::vector<ContourPoint> readContours(const std::filesystem::path& path);
void writeContours(const std::vector<ContourPoint>& points, const std::filesystem::path& path);

} // namespace tagmesh
