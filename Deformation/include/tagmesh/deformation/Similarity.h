#pragma once
// Global similarity from paired landmarks (stage 1 of the fit): translation = difference of
// the centroids, isotropic scale = ratio of the RMS radii about them, rotation = the polar
// decomposition of the cross-covariance, forced proper (det = +1).
#include <Eigen/Core>

namespace tagmesh {

struct Similarity {
  double scale = 1.0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  /// x -> scale * R * x + t, row by row (N x 3).
  Eigen::MatrixX3d apply(const Eigen::MatrixX3d& P) const;
  Eigen::Vector3d apply(const Eigen::Vector3d& p) const { return scale * (rotation * p) + translation; }
};

/// The similarity taking `source` (N x 3) onto `target` (N x 3) in the least-squares sense of
/// the method. Throws Error for N < 3, mismatched counts, non-finite input, coincident points
/// (zero RMS radius) or collinear points (rank < 2), which have no unique rotation.
Similarity estimateSimilarity(const Eigen::MatrixX3d& source, const Eigen::MatrixX3d& target);

} // namespace tagmesh
