#pragma once
// markers.csv: id,slice,frame,i,j,kind,x,y,z[,u,v]: material markers (tag intersections).
#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace tagmesh {

struct MarkerPoint {
  long id = 0;          ///< persistent across frames
  std::string slice;
  int frame = 0;
  int i = 0, j = 0;     ///< tag-line indices of the two families
  std::string kind;     ///< "grid", "endo" or "epi"
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  double u = -1, v = -1;
  bool hasPixel() const { return u >= 0 && v >= 0; }
};

std::vector<MarkerPoint> readMarkers(const std::filesystem::path& path);
void writeMarkers(const std::vector<MarkerPoint>& markers, const std::filesystem::path& path);

} // namespace tagmesh

namespace tagmesh {

/// Markers as a VTK XML PolyData point set (ASCII .vtp, one vertex per row, patient mm) with
/// point data id, frame, i, j and kind (0 grid, 1 endo, 2 epi), for ParaView and VTK.
void writeMarkersVtp(const std::vector<MarkerPoint>& markers, const std::filesystem::path& path);

} // namespace tagmesh
