#pragma once
// A point set as a VTK XML PolyData file (.vtp, ASCII): one vertex cell per point and
// integer point arrays, written atomically. Readable by VTK and ParaView; used for markers
// and landmarks, so these files need no VTK at write time.
#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace tagmesh {

struct IntPointArray {
  std::string name;
  std::vector<long> values; ///< one per point
};

/// Throws Error when an array's length differs from the number of points.
void writePointSetVtp(const std::filesystem::path& path, const std::vector<Eigen::Vector3d>& points,
                      const std::vector<IntPointArray>& arrays);

} // namespace tagmesh
