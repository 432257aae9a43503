#pragma once
// The image gives whole contours, the landmarks only samples of them (14 mm apart around the
// epicardium at the default sampling): between the samples a fitted surface cut by a slice
// plane can stray from the slice's contours by millimetres where the model is shaped unlike
// the subject. Contour attraction closes the gap the ICP way: cut the surface by each slice
// plane, pair every cut point with the nearest point of the slice's contour of the matching
// wall, and solve LSD again with those pairs as soft controls beside the landmarks.
#include "tagmesh/deformation/BasePlaneLimit.h"
#include "tagmesh/deformation/SurfacePoints.h"
#include "tagmesh/deformation/TriangleMesh.h"

#include <vector>

namespace tagmesh {

/// One image slice's contours: points in order, in the slice's plane.
struct PlaneContours {
  std::string slice;           ///< for messages
  Plane plane;                 ///< unit normal, either sign
  Eigen::MatrixX3d endo, epi;  ///< empty when absent
  bool closed = true;          ///< short-axis: closed loops; long-axis: open curves
  /// mm: an estimated contour (not an image's) is trusted to within this: cut points nearer
  /// are not pulled, farther ones only to this distance.
  double tolerance = 0;
  /// false: the endocardial curve only decides which wall a cut point is nearer, and
  /// endocardial cut points are not paired (withoutEpicardialTips' second half).
  bool endoIsTarget = true;
};

struct ContourAttractionOptions {
  int rounds = 1;            ///< cut-and-solve rounds after LSD (0: off)
  /// Weight of a cut point relative to a landmark's: 0.01 x LSD's 100 = 1, the weight of a
  /// Laplacian row, so the contours guide the surface between the landmarks without
  /// overriding its shape where SA and LA contours disagree by a millimetre.
  double scale = 0.01;
  double maxDistance = 3.0;  ///< mm; farther cut points are not paired (segmentation gaps)
  /// A cut point is paired only when its nearest contour is nearer than this fraction of the
  /// other wall's, so that no point is pulled across the myocardium.
  double ambiguity = 0.5;
};

/// Cut points of a surface paired with contour points.
struct ContourPairs {
  std::vector<SurfacePoint> points; ///< where the surface crosses a slice plane
  Eigen::MatrixX3d targets;         ///< the nearest contour points (m x 3)
  Eigen::VectorXd distances;        ///< |cut point - target|, mm
};

/// The surface's cut by every slice plane (one point per crossed edge), each paired with the
/// nearest point of that slice's contours: not beyond an open contour's ends, within
/// maxDistance, unambiguously nearer one wall, and on a triangle that crosses the plane along
/// the contour rather than grazing across it. Throws Error for a non-finite contour or
/// a plane without a unit normal.
ContourPairs contourPairs(const TriangleMesh& surface, const std::vector<PlaneContours>& contours,
                          const ContourAttractionOptions& options = {});

/// The contours with the last `mm` (along `axis`, apex to base) of each open epicardial curve
/// left out of the attraction. The epicardial tip of a long-axis segmentation lies beyond the
/// true apex (1.4 mm on ExampleData) and attraction to it carried the fit's apex as far; the
/// endocardial tip is kept. Each long-axis slice becomes two: the epicardial curve before the
/// tip with the endocardial curve, and the one after it with the endocardial curve only to
/// tell the walls apart. Closed contours, and all when mm is 0, are returned as they are.
/// Throws Error for a negative or non-finite mm or a zero axis.
std::vector<PlaneContours> withoutEpicardialTips(const std::vector<PlaneContours>& contours,
                                                 const Eigen::Vector3d& axis, double mm);

/// How far the surface's cuts lie from the contours: every cut point paired as above but
/// without the distance limit (mean and max, mm; zeros when nothing is cut).
struct ContourDistance {
  double mean = 0, max = 0;
  int points = 0;
};
ContourDistance contourDistance(const TriangleMesh& surface, const std::vector<PlaneContours>& contours);

} // namespace tagmesh
