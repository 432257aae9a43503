#pragma once
// Whether a fitted surface is sound enough to ship and to hand to the tet mesher: no
// triangle crossing another (a fold through the cavity or the wall), no triangle turned
// over against the model it came from, no sliver. CGAL stays inside SurfaceFolds.cxx.
#include "tagmesh/deformation/TriangleMesh.h"

#include <string>
#include <vector>

namespace tagmesh {

struct SurfaceFolds {
  int selfIntersecting = 0; ///< triangles crossing a non-adjacent one (CGAL, exact predicates)
  int flipped = 0;          ///< triangles whose normal turned more than 90 degrees from the reference's
  int slivers = 0;          ///< triangles of radius ratio below the floor
  double minRadiusRatio = 1;
  double floor = 0.2;
  std::vector<int> unsound; ///< ids of the triangles that fail a check, ascending
  bool sound() const { return selfIntersecting == 0 && flipped == 0 && slivers == 0; }
  /// "" when sound, else what is wrong, e.g. "12 self-intersecting triangles, min radius ratio 0.03".
  std::string problem() const;
};

/// The checks of `mesh`; `reference` (same connectivity: the model it was deformed from, in
/// the same orientation) decides which triangles are flipped; nullptr skips that check.
SurfaceFolds surfaceFolds(const TriangleMesh& mesh, const TriangleMesh* reference = nullptr, double floor = 0.2);

} // namespace tagmesh
