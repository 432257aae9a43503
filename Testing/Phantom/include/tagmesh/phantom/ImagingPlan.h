#pragma once
// Slice prescription of the phantom scan, planned on the subject's LV as a technologist
// would: SA slices perpendicular to the long axis from base to apex, LA slices through the
// long axis; SPAMM tag planes fixed in the scanner at end-diastole. Each slice is its own
// breath-hold: with misregistration the moving anatomy it shows is shifted in-plane, while
// the geometry and the tag planes stay as planned (as on a scanner).
#include "tagmesh/phantom/PhantomOptions.h"
#include "tagmesh/phantom/SubjectHeart.h"
#include "tagmesh/segmentation/SliceGeometry.h"
#include "tagmesh/segmentation/StudyManifest.h"

#include <string>
#include <vector>

namespace tagmesh::phantom {

/// A family of parallel tag planes {x : normal . (x - origin) = i * spacing}.
struct TagFamily {
  Eigen::Vector3d normal;
  double angleDeg = 0; ///< tag-line direction in the image, from the row (+u) axis towards +v
};

struct PlannedSlice {
  std::string name;
  SliceRole role = SliceRole::SA;
  SliceGeometry geometry;
  std::vector<TagFamily> tags; ///< 2 on SA (grid), 1 on LA (lines parallel to the SA planes)
  Eigen::Vector3d heartShift = Eigen::Vector3d::Zero(); ///< mm, in-plane: where this breath-hold puts the heart
};

struct ImagingPlan {
  std::vector<PlannedSlice> slices;
  Eigen::Vector3d tagOrigin = Eigen::Vector3d::Zero(); ///< plane i = 0 of every family passes here
  double tagSpacing = 7.0;
  std::vector<double> triggerTimes;                    ///< ms
};

ImagingPlan planImaging(const SubjectHeart& heart, const PhantomOptions& options);

/// Breath-hold misregistration of slice `index`: in the plane of g, length uniform in
/// [0, maxMm], direction uniform; its own seeded stream (no other draw moves).
Eigen::Vector3d breathHoldShift(std::uint64_t seed, int index, const SliceGeometry& g, double maxMm);

/// Tag-plane coordinate of scanner point xED (at t = 0) in units of tag spacing: tag line i
/// lies where this equals i.
inline double tagCoordinate(const ImagingPlan& plan, const TagFamily& f, const Eigen::Vector3d& xED)
{
  return f.normal.dot(xED - plan.tagOrigin) / plan.tagSpacing;
}

} // namespace tagmesh::phantom
