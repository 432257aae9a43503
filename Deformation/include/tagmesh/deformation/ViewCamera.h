#pragma once
// A perspective camera as VTK describes one (position, focal point, view up, vertical view
// angle) with the window it renders into, and the projection of points through
// model -> world -> view -> viewport, normalised to texture coordinates over the window:
// (0,0) the window's bottom-left corner, (1,1) its top-right, as VTK's display coordinates.
#include <Eigen/Core>

namespace tagmesh {

struct ViewCamera {
  Eigen::Vector3d position{0, 0, 1};
  Eigen::Vector3d focalPoint{0, 0, 0};
  Eigen::Vector3d viewUp{0, 1, 0};
  double viewAngleDeg = 30; ///< vertical, as vtkCamera's default
  int width = 300;          ///< window, pixels
  int height = 300;
};

/// Throws Error naming the field when the camera cannot project (coincident position and
/// focal point, view up along the view direction, angle outside (0, 180), empty window, NaN).
void validateCamera(const ViewCamera& camera);

/// World -> camera coordinates (right-handed, the camera looks down its -z axis).
Eigen::Matrix4d viewMatrix(const ViewCamera& camera);

/// Camera -> clip coordinates: the perspective of vtkPerspectiveTransform for the camera's
/// angle and the window's aspect ratio, with the depth range [near, far].
Eigen::Matrix4d projectionMatrix(const ViewCamera& camera, double nearDistance, double farDistance);

struct TextureProjection {
  Eigen::MatrixX2d texture; ///< (s, t) over the window; inside the view when both are in [0, 1]
  Eigen::VectorXd depth;    ///< distance in front of the camera along the view direction (<= 0: behind it)
};

/// Projects the rows of P (N x 3, model coordinates) through `model` (model -> world) and the
/// camera. Points behind the camera get depth <= 0 and texture coordinates that mean nothing.
TextureProjection projectToTexture(const Eigen::MatrixX3d& P, const ViewCamera& camera,
                                   const Eigen::Matrix4d& model = Eigen::Matrix4d::Identity());

} // namespace tagmesh
