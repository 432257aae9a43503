#pragma once
// CGAL's Surface_mesh_deformation (as-rigid-as-possible, Sorkine & Alexa 2007) as the
// comparison of the deformation benchmarks. CGAL stays behind this one file.
#include "tagmesh/deformation/TriangleMesh.h"

#include <vector>

namespace tagmesh::bench {

/// Whole mesh as region of interest, `controls` (vertex ids) moved to `targets` (m x 3),
/// preprocessing included, `iterations` ARAP iterations. Returns the deformed vertices.
Eigen::MatrixX3d cgalArapDeform(const TriangleMesh& mesh, const std::vector<int>& controls,
                                const Eigen::MatrixX3d& targets, unsigned iterations);

} // namespace tagmesh::bench
