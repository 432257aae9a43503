#include "tagmesh/deformation/Similarity.h"

#include "tagmesh/segmentation/Error.h"

#include <Eigen/Dense>

#include <cmath>

namespace tagmesh {

Eigen::MatrixX3d Similarity::apply(const Eigen::MatrixX3d& P) const
{
  return ((scale * (P * rotation.transpose())).rowwise() + translation.transpose()).eval();
}

namespace {

void checkSpread(const Eigen::MatrixX3d& centred, const char* which)
{
  // Singular values of the centred points = square roots of the 3 x 3 scatter's eigenvalues.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(centred.transpose() * centred, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d s = eig.eigenvalues().reverse().cwiseMax(0.0).cwiseSqrt();
  if (!(s[0] > 1e-9))
    throw Error(std::string("global similarity: all ") + which + " landmarks coincide");
  if (s[1] < 1e-6 * s[0])
    throw Error(std::string("global similarity: the ") + which +
                " landmarks are collinear, so the rotation about their line is undetermined");
}

} // namespace

Similarity estimateSimilarity(const Eigen::MatrixX3d& source, const Eigen::MatrixX3d& target)
{
  if (source.rows() != target.rows())
    throw Error("global similarity: " + std::to_string(source.rows()) + " model landmarks but " +
                std::to_string(target.rows()) + " image landmarks");
  if (source.rows() < 3)
    throw Error("global similarity: at least 3 landmark pairs are needed, found " + std::to_string(source.rows()));
  if (!source.allFinite() || !target.allFinite())
    throw Error("global similarity: landmarks contain NaN or infinite coordinates");
  const Eigen::RowVector3d cs = source.colwise().mean(), ct = target.colwise().mean();
  const Eigen::MatrixX3d S = source.rowwise() - cs, T = target.rowwise() - ct;
  checkSpread(S, "model");
  checkSpread(T, "image");
  Similarity out;
  const double rs = std::sqrt(S.squaredNorm() / S.rows()), rt = std::sqrt(T.squaredNorm() / T.rows());
  out.scale = rt / rs;
  // Cross-covariance H = sum t_i s_i^T = U Sigma V^T; its polar factor U V^T is the best
  // rotation, with the last axis flipped when that would be a reflection.
  const Eigen::Matrix3d H = T.transpose() * S;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  out.rotation = svd.matrixU() * D * svd.matrixV().transpose();
  out.translation = ct.transpose() - out.scale * (out.rotation * cs.transpose());
  return out;
}

} // namespace tagmesh
