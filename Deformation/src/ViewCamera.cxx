#include "tagmesh/deformation/ViewCamera.h"

#include "tagmesh/segmentation/Error.h"

#include <Eigen/Geometry>

#include <cmath>

namespace tagmesh {

void validateCamera(const ViewCamera& c)
{
  if (!c.position.allFinite() || !c.focalPoint.allFinite() || !c.viewUp.allFinite())
    throw Error("camera: position, focal point and view up must be finite numbers");
  const Eigen::Vector3d d = c.focalPoint - c.position;
  if (!(d.norm() > 0))
    throw Error("camera: the position and the focal point coincide");
  if (!(c.viewUp.norm() > 0) || d.normalized().cross(c.viewUp.normalized()).norm() < 1e-9)
    throw Error("camera: view up is zero or along the view direction");
  if (!(c.viewAngleDeg > 0 && c.viewAngleDeg < 180))
    throw Error("camera: view angle " + std::to_string(c.viewAngleDeg) + " deg is outside (0, 180)");
  if (c.width < 1 || c.height < 1)
    throw Error("camera: window size " + std::to_string(c.width) + " x " + std::to_string(c.height) +
                " must be at least 1 x 1 pixels");
}

Eigen::Matrix4d viewMatrix(const ViewCamera& c)
{
  validateCamera(c);
  const Eigen::Vector3d back = (c.position - c.focalPoint).normalized(); // camera +z
  const Eigen::Vector3d right = c.viewUp.cross(back).normalized();        // camera +x
  const Eigen::Vector3d up = back.cross(right);                           // camera +y, view up made orthogonal
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = right.transpose();
  m.block<1, 3>(1, 0) = up.transpose();
  m.block<1, 3>(2, 0) = back.transpose();
  m.block<3, 1>(0, 3) = -m.block<3, 3>(0, 0) * c.position;
  return m;
}

Eigen::Matrix4d projectionMatrix(const ViewCamera& c, double n, double f)
{
  validateCamera(c);
  if (!(n > 0 && f > n))
    throw Error("camera: the depth range needs 0 < near < far");
  const double cot = 1.0 / std::tan(c.viewAngleDeg * M_PI / 360.0);
  const double aspect = static_cast<double>(c.width) / c.height;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = cot / aspect;
  p(1, 1) = cot;
  p(2, 2) = -(f + n) / (f - n);
  p(2, 3) = -2 * f * n / (f - n);
  p(3, 2) = -1;
  return p;
}

TextureProjection projectToTexture(const Eigen::MatrixX3d& P, const ViewCamera& c, const Eigen::Matrix4d& model)
{
  // x and y of the clip coordinates do not depend on the depth range: use the view and the
  // angle directly, the same numbers as projectionMatrix() followed by the perspective divide.
  const Eigen::Matrix4d mv = viewMatrix(c) * model;
  const double cot = 1.0 / std::tan(c.viewAngleDeg * M_PI / 360.0);
  const double aspect = static_cast<double>(c.width) / c.height;
  TextureProjection out;
  out.texture.resize(P.rows(), 2);
  out.depth.resize(P.rows());
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const Eigen::Vector3d q = mv.topLeftCorner<3, 3>() * P.row(i).transpose() + mv.topRightCorner<3, 1>();
    const double depth = -q.z();
    out.depth(i) = depth;
    const double w = depth > 0 ? depth : 1e-300;
    out.texture(i, 0) = 0.5 * (cot / aspect * q.x() / w + 1.0);
    out.texture(i, 1) = 0.5 * (cot * q.y() / w + 1.0);
  }
  return out;
}

} // namespace tagmesh
