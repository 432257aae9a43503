#include "tagmesh/deformation/VisibleVertices.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tagmesh {

std::vector<bool> visibleVertices(const TriangleMesh& mesh, const ViewCamera& c, const TextureProjection& p,
                                  double tolerancePixels)
{
  const int W = c.width, H = c.height;
  const Eigen::Index n = mesh.V.rows();
  // Window pixel positions (origin top-left, y down) of the vertices.
  Eigen::MatrixX2d px(n, 2);
  px.col(0) = p.texture.col(0) * W;
  px.col(1) = (1.0 - p.texture.col(1).array()) * H;
  std::vector<float> zbuf(static_cast<std::size_t>(W) * H, std::numeric_limits<float>::infinity());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const int a = mesh.F(f, 0), b = mesh.F(f, 1), d = mesh.F(f, 2);
    const double za = p.depth(a), zb = p.depth(b), zd = p.depth(d);
    if (!(za > 0 && zb > 0 && zd > 0))
      continue; // not clipped against the camera plane: a triangle behind the eye hides nothing of interest
    const Eigen::Vector2d A = px.row(a), B = px.row(b), D = px.row(d);
    const double area = (B - A).x() * (D - A).y() - (B - A).y() * (D - A).x();
    if (std::abs(area) < 1e-12)
      continue;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({A.x(), B.x(), D.x()}))));
    const int x1 = std::min(W - 1, static_cast<int>(std::ceil(std::max({A.x(), B.x(), D.x()}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({A.y(), B.y(), D.y()}))));
    const int y1 = std::min(H - 1, static_cast<int>(std::ceil(std::max({A.y(), B.y(), D.y()}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2d q(x + 0.5, y + 0.5);
        const double wa = ((B - q).x() * (D - q).y() - (B - q).y() * (D - q).x()) / area;
        const double wb = ((D - q).x() * (A - q).y() - (D - q).y() * (A - q).x()) / area;
        const double wd = 1.0 - wa - wb;
        if (wa < -1e-9 || wb < -1e-9 || wd < -1e-9)
          continue;
        // Perspective-correct depth: 1/z is linear in screen space.
        const float z = static_cast<float>(1.0 / (wa / za + wb / zb + wd / zd));
        float& slot = zbuf[static_cast<std::size_t>(y) * W + x];
        slot = std::min(slot, z);
      }
  }
  const double footprint = 2.0 * std::tan(c.viewAngleDeg * M_PI / 360.0) / H; // pixel size per unit depth
  std::vector<bool> visible(n, false);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double z = p.depth(i);
    const double s = p.texture(i, 0), t = p.texture(i, 1);
    if (!(z > 0 && s >= 0 && s <= 1 && t >= 0 && t <= 1))
      continue;
    const int x = std::min(W - 1, static_cast<int>(px(i, 0))), y = std::min(H - 1, static_cast<int>(px(i, 1)));
    const float front = zbuf[static_cast<std::size_t>(y) * W + x];
    visible[i] = z <= front + tolerancePixels * footprint * z;
  }
  return visible;
}

} // namespace tagmesh
