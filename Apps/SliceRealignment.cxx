#include "SliceRealignment.h"

#include "tagmesh/deformation/ContourAttraction.h"
#include "tagmesh/deformation/SurfacePoints.h"

#include <algorithm>

namespace tagmesh::app {

SliceAlignment offsetsToSurface(const std::vector<SliceContours>& slices, const TriangleMesh& surface, int minPairs)
{
  SliceAlignment out;
  const std::vector<PlaneContours> planes = toPlaneContours(slices);
  for (std::size_t i = 0; i < slices.size(); ++i) {
    const SliceContours& s = slices[i];
    SliceShift shift;
    shift.slice = s.slice;
    const ContourPairs pairs = contourPairs(surface, {planes[i]});
    if (pairs.targets.rows() >= minPairs) {
      const Eigen::MatrixX3d cut = surfacePointPositions(pairs.points, surface);
      const Eigen::Vector3d m = (cut - pairs.targets).colwise().mean().transpose();
      shift.shift = m - m.dot(s.normal) * s.normal;
      shift.crossings = static_cast<int>(pairs.targets.rows());
    }
    out.shifts.push_back(shift);
  }
  return out;
}

SliceRealignment realignToFit(const std::vector<SliceContours>& slices, const PreparedModel& prepared,
                              const FitRequest& request, const SliceRealignmentOptions& options)
{
  SliceRealignment out;
  out.slices = slices;
  for (const SliceContours& s : slices)
    out.shifts[s.slice] = Eigen::Vector3d::Zero();
  while (out.rounds < options.maxRounds) {
    const SliceFit fit = fitSlices(out.slices, prepared, request);
    SliceAlignment step = offsetsToSurface(out.slices, fit.checked.fit.fitted, options.minPairs);
    out.lastLargestMm = 0;
    for (SliceShift& s : step.shifts) {
      Eigen::Vector3d& total = out.shifts[s.slice];
      const Eigen::Vector3d wanted = total + s.shift;
      if (wanted.norm() > options.maxMoveMm) // no farther than the cap from the crossings' shift
        s.shift = options.maxMoveMm / wanted.norm() * wanted - total;
      total += s.shift;
      out.lastLargestMm = std::max(out.lastLargestMm, s.shift.norm());
    }
    out.slices = shiftSlices(out.slices, step);
    ++out.rounds;
    if (out.lastLargestMm < options.stopMm)
      break;
  }
  return out;
}

} // namespace tagmesh::app
