#pragma once
// The muscle-slab comparison of the volumetric Laplacian review: a thin slab with both short
// ends fixed and a small central patch of its top pushed up, deformed four ways (surface or
// volume, single or bi-Laplacian), with the figures that tell them apart. The surface methods
// edit the boundary triangles with the top face as the region of interest (the rest of the
// boundary stays, as in Laplacian surface editing) and leave the interior vertices alone.
#include "tagmesh/deformation/TetMesh.h"
#include "tagmesh/deformation/TriangleMesh.h"

#include <string>
#include <vector>

namespace tagmesh {

struct SlabOptions {
  Eigen::Vector3d size{100, 30, 10};  ///< mm; x is the long axis, z the thickness
  Eigen::Vector3i cells{40, 12, 4};
  double handleHalfWidth = 5;         ///< mm: the top patch |x - 50| <= w, |y - 15| <= w
  double lift = 10;                   ///< mm, along +z
  bool uniformSurfaceWeights = false; ///< surface methods with the uniform Laplacian (default cotangent)
};

struct SlabResult {
  std::string method;                 ///< "surface single", "surface bi", "volume single", "volume bi"
  TetMesh tets;                       ///< deformed (surface methods move boundary vertices only)
  TriangleMesh surface;               ///< deformed boundary surface
  double volumeChangePercent = 0;     ///< of the enclosed volume
  double bottomLift = 0;              ///< mm: mean rise of the bottom face under the handle
  int invertedTets = 0;
  double maxTopNormalAngleDeg = 0;    ///< between adjacent faces of the top
};

/// The four results, in the order surface single, surface bi, volume single, volume bi.
std::vector<SlabResult> slabComparison(const SlabOptions& options = {});

} // namespace tagmesh
