#include "tagmesh/segmentation/TagLattice.h"

#include "tagmesh/segmentation/TagCrossings.h"

#include <Eigen/Dense>

#include <cmath>

namespace tagmesh {
namespace {

// Each crossing's line coordinate along a family, less the family's common offset (the
// circular mean of the fractional parts), so that rounding finds the line it lies on.
std::vector<double> lineCoordinates(const std::vector<Eigen::Vector2d>& crossings, const TagFamily& f)
{
  double ku, kv;
  waveVector(f, ku, kv);
  std::vector<double> c;
  double s = 0, co = 0;
  for (const Eigen::Vector2d& p : crossings) {
    c.push_back(ku * p.x() + kv * p.y());
    s += std::sin(2 * M_PI * c.back());
    co += std::cos(2 * M_PI * c.back());
  }
  const double offset = std::atan2(s, co) / (2 * M_PI);
  for (double& x : c)
    x -= offset;
  return c;
}

// The rms residual of a cubic map from (i, j) to pixels fitted to the crossings used: what a
// smooth bend of the tags leaves of the affine fit's.
double cubicRms(const std::vector<Eigen::Vector2d>& p, const std::vector<Eigen::Vector2i>& ij, const std::vector<bool>& use)
{
  std::vector<std::size_t> rows;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (use[k])
      rows.push_back(k);
  Eigen::MatrixXd A(static_cast<Eigen::Index>(rows.size()), 10), B(static_cast<Eigen::Index>(rows.size()), 2);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double i = ij[rows[r]].x(), j = ij[rows[r]].y();
    A.row(r) << 1, i, j, i * i, i * j, j * j, i * i * i, i * i * j, i * j * j, j * j * j;
    B.row(r) = p[rows[r]].transpose();
  }
  const Eigen::MatrixXd X = A.colPivHouseholderQr().solve(B);
  return std::sqrt((A * X - B).rowwise().squaredNorm().mean());
}

std::optional<TagLattice> fitOn(const std::vector<Eigen::Vector2d>& p, const std::vector<Eigen::Vector2i>& ij,
                                const std::vector<bool>& use)
{
  Eigen::MatrixXd A(0, 3), B(0, 2);
  std::vector<int> rows;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (use[k])
      rows.push_back(static_cast<int>(k));
  if (rows.size() < 6)
    return std::nullopt;
  A.resize(static_cast<Eigen::Index>(rows.size()), 3);
  B.resize(static_cast<Eigen::Index>(rows.size()), 2);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    A.row(r) << ij[rows[r]].x(), ij[rows[r]].y(), 1;
    B.row(r) = p[rows[r]].transpose();
  }
  const Eigen::Matrix<double, 3, 2> X = A.colPivHouseholderQr().solve(B);
  TagLattice l;
  l.map = X.transpose();
  l.count = static_cast<int>(rows.size());
  l.rms = std::sqrt((A * X - B).rowwise().squaredNorm().mean());
  return l;
}

} // namespace

std::optional<TagLattice> fitTagLattice(const std::vector<Eigen::Vector2d>& crossings, const TagFamily& a,
                                        const TagFamily& b, double maxRms)
{
  const std::vector<double> u = lineCoordinates(crossings, a), v = lineCoordinates(crossings, b);
  std::vector<Eigen::Vector2i> ij;
  for (std::size_t k = 0; k < crossings.size(); ++k)
    ij.emplace_back(static_cast<int>(std::lround(u[k])), static_cast<int>(std::lround(v[k])));
  std::optional<TagLattice> l = fitOn(crossings, ij, std::vector<bool>(crossings.size(), true));
  if (!l)
    return l;
  std::vector<bool> near(crossings.size());
  const double cut = std::max(0.3, 3 * l->rms);
  for (std::size_t k = 0; k < crossings.size(); ++k)
    near[k] = (l->at(ij[k].x(), ij[k].y()) - crossings[k]).norm() <= cut;
  l = fitOn(crossings, ij, near);
  // Most crossings on it (a few pulled off by the blood), and no smooth bend left over: noise
  // alone leaves a cubic map about as far from the crossings as the lattice.
  if (!l || !(l->rms <= maxRms) || l->count < 0.9 * static_cast<double>(crossings.size()) ||
      std::abs(l->map.leftCols<2>().determinant()) < 1e-6)
    return std::nullopt;
  if (l->count >= 30 && l->rms > 0.05 && cubicRms(crossings, ij, near) < 0.7 * l->rms)
    return std::nullopt;
  return l;
}

std::vector<Eigen::Vector2d> latticeCrossings(const TagLattice& l, const TagFamilyResponse& a,
                                              const TagFamilyResponse& b, const Contour2D& endo, const Contour2D& epi,
                                              double minMagnitudeFraction)
{
  std::vector<Eigen::Vector2d> out;
  const std::vector<Eigen::Vector2d> wall = myocardialPixels(endo, epi, a.real.columns, a.real.rows);
  if (wall.empty())
    return out;
  const auto [minA, minB] = magnitudeFloors(a, b, wall, minMagnitudeFraction);
  // The index range covering the wall: the wall's pixels taken back through the map.
  const Eigen::Matrix2d toIndex = l.map.leftCols<2>().inverse();
  double i0 = 1e300, i1 = -1e300, j0 = 1e300, j1 = -1e300;
  for (const Eigen::Vector2d& p : wall) {
    const Eigen::Vector2d ij = toIndex * (p - l.map.col(2));
    i0 = std::min(i0, ij.x());
    i1 = std::max(i1, ij.x());
    j0 = std::min(j0, ij.y());
    j1 = std::max(j1, ij.y());
  }
  for (int i = static_cast<int>(std::floor(i0)) - 1; i <= static_cast<int>(std::ceil(i1)) + 1; ++i)
    for (int j = static_cast<int>(std::floor(j0)) - 1; j <= static_cast<int>(std::ceil(j1)) + 1; ++j) {
      const Eigen::Vector2d p = l.at(i, j);
      if (a.real.inside(p.x(), p.y()) && insideMyocardium(endo, epi, p) && responseMagnitude(a, p) >= minA &&
          responseMagnitude(b, p) >= minB)
        out.push_back(p);
    }
  return out;
}

} // namespace tagmesh
