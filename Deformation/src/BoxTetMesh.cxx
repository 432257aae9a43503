#include "tagmesh/deformation/BoxTetMesh.h"

#include "tagmesh/segmentation/Error.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>

namespace tagmesh {

TetMesh boxTetMesh(const Eigen::Vector3d& size, const Eigen::Vector3i& cells, const Eigen::Vector3d& origin)
{
  if (!(size.minCoeff() > 0) || cells.minCoeff() < 1)
    throw Error("box tet mesh: size and cell counts must be positive");
  const int nx = cells.x() + 1, ny = cells.y() + 1, nz = cells.z() + 1;
  TetMesh m;
  m.V.resize(static_cast<Eigen::Index>(nx) * ny * nz, 3);
  auto id = [&](int i, int j, int k) { return i + nx * (j + ny * k); };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        m.V.row(id(i, j, k)) = (origin + size.cwiseProduct(Eigen::Vector3d(i, j, k).cwiseQuotient(cells.cast<double>())))
                                   .transpose();
  std::vector<Eigen::Vector4i> tets;
  const std::array<std::array<int, 3>, 6> perms{{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (int k = 0; k < cells.z(); ++k)
    for (int j = 0; j < cells.y(); ++j)
      for (int i = 0; i < cells.x(); ++i)
        for (const auto& p : perms) {
          std::array<int, 3> c{i, j, k};
          Eigen::Vector4i t;
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[p[s]];
            t[s + 1] = id(c[0], c[1], c[2]);
          }
          const Eigen::Vector3d a = m.V.row(t[0]), b = m.V.row(t[1]), cc = m.V.row(t[2]), d = m.V.row(t[3]);
          if ((b - a).dot((cc - a).cross(d - a)) < 0)
            std::swap(t[2], t[3]);
          tets.push_back(t);
        }
  m.T.resize(static_cast<Eigen::Index>(tets.size()), 4);
  for (std::size_t t = 0; t < tets.size(); ++t)
    m.T.row(static_cast<Eigen::Index>(t)) = tets[t].transpose();
  return m;
}

} // namespace tagmesh
