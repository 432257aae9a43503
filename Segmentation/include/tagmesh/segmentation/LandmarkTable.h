#pragma once
// landmarks.csv (paired landmarks): id,label,slice,model_x,model_y,model_z,image_x,image_y,
// image_z[,triangle,bary_u,bary_v][,index]. Model point i is moved to image point i. Without
// the triangle columns the model point is placed on the mesh by closest point.
#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace tagmesh {

struct LandmarkPair {
  long id = 0;
  std::string label;   ///< e.g. "SA/endo", free text
  std::string slice;
  int index = -1;      ///< order along its contour, -1 when not from a contour
  Eigen::Vector3d model = Eigen::Vector3d::Zero();
  Eigen::Vector3d image = Eigen::Vector3d::Zero();
  int triangle = -1;   ///< model triangle id, -1 when unknown
  double u = 0, v = 0; ///< barycentric coordinates in that triangle
  double weight = 1;   ///< relative weight in the fit (its contour's point weights, less at a gap's end)
};

std::vector<LandmarkPair> readLandmarks(const std::filesystem::path& path);
void writeLandmarks(const std::vector<LandmarkPair>& pairs, const std::filesystem::path& path);

} // namespace tagmesh
