#include "tagmesh/deformation/BasePlaneLimit.h"

#include "tagmesh/segmentation/Error.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <string>

namespace tagmesh {

Plane basePlaneThrough(const Eigen::MatrixX3d& ends, const Eigen::Vector3d& axis, const Eigen::MatrixX3d& landmarks)
{
  if (ends.rows() < 3)
    throw Error("base plane: " + std::to_string(ends.rows()) + " long-axis ends, at least 3 are needed");
  if (!ends.allFinite() || !landmarks.allFinite() || !axis.allFinite() || !(axis.norm() > 0))
    throw Error("base plane: non-finite ends, landmarks or axis");
  Plane p;
  p.point = ends.colwise().mean().transpose();
  p.normal = axis.normalized();
  const Eigen::MatrixX3d X = ends.rowwise() - p.point.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(X.transpose() * X);
  // A plane only when the ends spread in two directions, and one not far from across the axis.
  const Eigen::Vector3d n = es.eigenvectors().col(0);
  if (es.eigenvalues()(1) > 1e-3 * es.eigenvalues()(2) && std::abs(n.dot(p.normal)) > std::cos(M_PI / 6))
    p.normal = n.dot(p.normal) > 0 ? n : Eigen::Vector3d(-n);
  double out = 0;
  for (Eigen::Index i = 0; i < landmarks.rows(); ++i)
    out = std::max(out, p.signedDistance(landmarks.row(i).transpose()));
  p.point += out * p.normal;
  return p;
}

LimitedDeformation laplacianDeformationBelowPlane(const TriangleMesh& mesh,
                                                  std::shared_ptr<const MeshConnectivity> connectivity,
                                                  const std::vector<SurfacePoint>& landmarks,
                                                  const Eigen::MatrixX3d& targets, const Plane& base,
                                                  const LsdOptions& lsd, const BaseLimitOptions& o,
                                                  const Eigen::VectorXd& scales)
{
  if (!(base.point.allFinite() && base.normal.allFinite() && std::abs(base.normal.norm() - 1) < 1e-9))
    throw Error("base plane: point and unit normal must be finite");
  if (!(std::isfinite(o.tolerance) && o.tolerance >= 0) || o.maxRounds < 0)
    throw Error("base plane: tolerance must not be negative, rounds not negative");
  if (static_cast<Eigen::Index>(landmarks.size()) != targets.rows())
    throw Error("base plane: " + std::to_string(landmarks.size()) + " landmarks but " +
                std::to_string(targets.rows()) + " targets");
  if (scales.size() != 0 && scales.size() != targets.rows())
    throw Error("base plane: " + std::to_string(scales.size()) + " scales for " + std::to_string(targets.rows()) +
                " landmarks");
  LimitedDeformation d;
  d.controls = landmarks;
  Eigen::VectorXd s = scales.size() != 0 ? scales : Eigen::VectorXd::Ones(targets.rows());
  d.targets = targets;
  std::vector<char> limited(mesh.V.rows(), 0);
  std::vector<int> held;
  for (int round = 0;; ++round) {
    d.system = std::make_shared<const ConstrainedLaplacian>(connectivity, mesh, d.controls, lsd.weight, "LSD", s);
    d.V = laplacianSurfaceDeformation(mesh, *d.system, d.targets, lsd);
    d.rounds = round;
    std::vector<int> beyond;
    for (Eigen::Index i = 0; i < d.V.rows(); ++i)
      if (!limited[i] && base.signedDistance(d.V.row(i).transpose()) > o.tolerance)
        beyond.push_back(static_cast<int>(i));
    if (beyond.empty())
      break;
    if (round == o.maxRounds)
      throw Error("base plane: " + std::to_string(beyond.size()) + " vertices still beyond the base plane after " +
                  std::to_string(o.maxRounds) + " rounds");
    for (int i : beyond) {
      limited[i] = 1;
      held.push_back(i);
      d.controls.push_back(SurfacePoint::atVertex(i));
    }
    s.conservativeResize(static_cast<Eigen::Index>(d.controls.size()));
    s.tail(static_cast<Eigen::Index>(beyond.size())).setOnes();
    // Every held vertex keeps its place in the plane as the last solve moved it along it.
    d.targets.conservativeResize(static_cast<Eigen::Index>(d.controls.size()), 3);
    for (std::size_t k = 0; k < held.size(); ++k) {
      const Eigen::Vector3d x = d.V.row(held[k]).transpose();
      d.targets.row(static_cast<Eigen::Index>(landmarks.size() + k)) =
          (x - base.signedDistance(x) * base.normal).transpose();
    }
  }
  d.limitedVertices = static_cast<int>(held.size());
  return d;
}

} // namespace tagmesh
