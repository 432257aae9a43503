#pragma once
// Exact endo- and epicardial contours: where the deformed surfaces cross a slice's centre
// plane at time t, found by rays from a point inside the LV cavity in that plane, resampled
// evenly (1.5 mm apart by default). SA contours are closed; LA contours are open curves whose ends
// lie on the base plane. They include the slice's breath-hold shift (where the heart appears in
// that slice's image).
#include "tagmesh/phantom/ImagingPlan.h"
#include "tagmesh/phantom/SubjectHeart.h"

#include <Eigen/Core>

namespace tagmesh::phantom {

enum class Wall { Endo, Epi };

struct TruthContour {
  Eigen::MatrixX3d points; ///< scanner LPS mm, in order; empty when the plane misses the wall
  bool closed = true;
};

TruthContour truthContour(const SubjectHeart& heart, const PlannedSlice& slice, double t, Wall wall,
                          double spacing = 1.5);

} // namespace tagmesh::phantom
