#pragma once
// Grayscale-texture deformation (cosmetic-surgery simulation): every vertex is projected
// through the camera to texture coordinates, the blurred mask (ScreenMask.h) gives its weight
// W in [0, 1], and it moves by V' = V + W * D. D is one vector for all vertices, or the vertex
// normal times a magnitude (normals turned, all together, to face the camera, so a positive
// magnitude raises the surface towards the viewer). Only vertices the camera sees move,
// unless asked otherwise.
#include "tagmesh/deformation/TriangleMesh.h"
#include "tagmesh/deformation/ViewCamera.h"
#include "tagmesh/segmentation/FloatImage.h"

#include <vector>

namespace tagmesh {

struct TextureDeformationOptions {
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero(); ///< D, mesh units (when not along the normal)
  bool alongNormal = false;                               ///< D_i = magnitude * n_i
  double magnitude = 0;
  bool visibleOnly = true;
};

struct TextureDeformation {
  TriangleMesh mesh;            ///< deformed
  Eigen::VectorXd weight;       ///< W per vertex (0 for vertices that do not move)
  std::vector<bool> visible;    ///< seen by the camera (without visibleOnly: inside the view, hidden or not)
  Eigen::MatrixX3d displacement; ///< W_i * D_i per vertex
};

/// Throws Error for an empty or non-finite mesh, an empty weight image, a bad camera or a
/// non-finite D.
TextureDeformation textureDeformation(const TriangleMesh& mesh, const FloatImage& weights, const ViewCamera& camera,
                                      const TextureDeformationOptions& options);

/// The figures of the blur comparison.
struct TextureDeformationMeasures {
  double requested = 0;       ///< |D| (the largest |D_i| along normals)
  double maxDisplacement = 0; ///< largest |W_i D_i| reached
  int movedVertices = 0;      ///< W > 0
  double maxGradient = 0;     ///< largest |u_i - u_j| / |x_i - x_j| over mesh edges: the steepest slope of the displacement field
  double maxCreaseDeg = 0;    ///< largest increase of the angle between the normals of two adjacent triangles
};

TextureDeformationMeasures measureTextureDeformation(const TriangleMesh& before, const TextureDeformation& result,
                                                     double requested);

} // namespace tagmesh
