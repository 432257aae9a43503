#pragma once
// Points a user clicked in the LV cavity, one per short-axis slice at most (`--points CSV`,
// columns slice,x,y,z in patient mm): each slice's search starts in the pool it falls in.
#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace tagmesh {

struct SlicePoint {
  std::string slice;
  Eigen::Vector3d x = Eigen::Vector3d::Zero(); ///< patient mm
};

/// Reads slice,x,y,z (extra columns ignored). Throws Error naming the file and row on a bad
/// row, and when a slice is named twice.
std::vector<SlicePoint> readSlicePoints(const std::filesystem::path& path);

} // namespace tagmesh
