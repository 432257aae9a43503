#include "tagmesh/segmentation/CarriedContour.h"

#include <Eigen/Dense>

#include <cmath>

namespace tagmesh {

std::optional<Eigen::Matrix<double, 2, 3>> pairedAffineMap(const std::vector<Eigen::Vector2d>& from,
                                                           const std::vector<Eigen::Vector2d>& to,
                                                           std::size_t minPairs)
{
  if (from.size() != to.size() || from.size() < std::max<std::size_t>(3, minPairs))
    return std::nullopt;
  const Eigen::Index n = static_cast<Eigen::Index>(from.size());
  Eigen::MatrixXd X(n, 3), Y(n, 2);
  for (Eigen::Index k = 0; k < n; ++k) {
    X.row(k) << from[k].x(), from[k].y(), 1.0;
    Y.row(k) = to[k].transpose();
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  if (qr.rank() < 3)
    return std::nullopt; // the markers on one line
  const Eigen::MatrixXd M = qr.solve(Y); // 3 x 2
  Eigen::Matrix<double, 2, 3> map = M.transpose();
  const double det = map.leftCols<2>().determinant();
  if (!(det > 0.25 && det < 4.0))
    return std::nullopt; // a fold or a blow-up, not a heart's motion over a frame
  return map;
}

Contour2D mappedBack(const Contour2D& c, const Eigen::Matrix<double, 2, 3>& map)
{
  Contour2D out = c;
  const Eigen::Matrix2d inverse = map.leftCols<2>().inverse();
  for (Eigen::Vector2d& p : out.points)
    p = inverse * (p - map.col(2));
  return out;
}

} // namespace tagmesh
