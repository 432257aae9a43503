#pragma once
// One imaged slice through the heart cycle: geometry plus one 16-bit image per frame.
#include "tagmesh/segmentation/SliceGeometry.h"

#include <cstdint>
#include <string>
#include <vector>

namespace tagmesh {

struct SliceImage {
  SliceGeometry geometry;
  std::vector<double> triggerTimes;             ///< ms after the R wave, one per frame
  std::vector<std::vector<std::uint16_t>> frames; ///< row-major, rows x columns each

  int frameCount() const { return static_cast<int>(frames.size()); }
  std::uint16_t at(int frame, int u, int v) const
  {
    return frames[frame][static_cast<std::size_t>(v) * geometry.columns + u];
  }
};

} // namespace tagmesh
