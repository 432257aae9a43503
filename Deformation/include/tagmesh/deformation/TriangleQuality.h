#pragma once
// Triangle quality as the radius ratio t = 2r/R (inradius r, circumradius R): 1 for an
// equilateral triangle, 0 for a degenerate one. VTK's TriangleRadiusRatio is its
// reciprocal R/(2r).
#include "tagmesh/deformation/TriangleMesh.h"

#include <vector>

namespace tagmesh {

/// Radius ratio of every triangle (#F).
Eigen::VectorXd radiusRatios(const TriangleMesh& mesh);

struct QualityStats {
  double mean = 0, min = 0, max = 0;
  double p5 = 0, p50 = 0, p95 = 0;   ///< percentiles
  std::vector<int> histogram;        ///< counts in equal bins over [0, 1]
};

QualityStats qualityStats(const Eigen::VectorXd& ratios, int bins = 20);

} // namespace tagmesh
