#include "tagmesh/landmarks/ContourStackSurface.h"

#include "tagmesh/landmarks/LVFrame.h"
#include "tagmesh/landmarks/PlanarPolygon.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/Median.h"

#include <vtkCleanPolyData.h>
#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tagmesh {
namespace {

// Signed distance (negative inside) from p to the closed polygon P (N x 2).
double signedDistance(const Eigen::MatrixX2d& P, const Eigen::Vector2d& p)
{
  double best = std::numeric_limits<double>::max();
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const Eigen::Vector2d a = P.row(i).transpose(), b = P.row((i + 1) % P.rows()).transpose();
    const Eigen::Vector2d ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    best = std::min(best, (a + t * ab - p).squaredNorm());
  }
  return pointInPolygon(P, p) ? -std::sqrt(best) : std::sqrt(best);
}

// One wall (endo or epi) through the stack: per-slice distance images, interpolated between
// slice levels, kept constant above the top slice and closed linearly below the bottom one so
// that the deepest point closes at `closeLevel`.
struct WallVolume {
  std::vector<double> levels;             ///< ascending (apex -> base)
  std::vector<std::vector<float>> images; ///< nx * ny each
  double closeLevel = 0;
  double depth = 0;                        ///< largest inside distance of the bottom slice

  double at(std::size_t pixel, double h) const
  {
    if (h >= levels.back())
      return images.back()[pixel];
    if (h <= levels.front()) {
      const double span = std::max(levels.front() - closeLevel, 1e-6);
      return images.front()[pixel] + depth * (levels.front() - h) / span;
    }
    const std::size_t k = std::upper_bound(levels.begin(), levels.end(), h) - levels.begin();
    const double w = (h - levels[k - 1]) / (levels[k] - levels[k - 1]);
    return (1 - w) * images[k - 1][pixel] + w * images[k][pixel];
  }
};

} // namespace

void contourStackSurface(const std::vector<SliceContours>& slices, const ContourStackOptions& o, Eigen::MatrixX3d& V,
                         Eigen::MatrixX3i& F)
{
  if (!(o.voxel > 0.05))
    throw Error("model building: voxel size must be above 0.05 mm, found " + std::to_string(o.voxel));
  const LVFrame frame = imageLVFrame(slices);
  std::vector<const SliceContours*> sa;
  for (const auto& s : slices)
    if (s.role == SliceRole::SA && s.epi.rows() >= 3)
      sa.push_back(&s);
  if (sa.size() < 3)
    throw Error("model building: needs at least 3 short-axis slices with an epicardium, found " +
                std::to_string(sa.size()));
  // Stack frame: n along the SA normals (apex -> base), e1, e2 in plane, right-handed.
  Eigen::Vector3d n = sa[0]->normal.dot(frame.axis) >= 0 ? sa[0]->normal : Eigen::Vector3d(-sa[0]->normal);
  for (const SliceContours* s : sa)
    if (std::abs(s->normal.dot(n)) < std::cos(5.0 * M_PI / 180.0))
      throw Error("model building: short-axis slice " + s->slice + " is not parallel to " + sa[0]->slice);
  const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  const Eigen::Vector3d o0 = frame.base;
  auto level = [&](const Eigen::Vector3d& x) { return (x - o0).dot(n); };
  auto inPlane = [&](const Eigen::MatrixX3d& P) {
    Eigen::MatrixX2d Q(P.rows(), 2);
    for (Eigen::Index i = 0; i < P.rows(); ++i)
      Q.row(i) << (P.row(i).transpose() - o0).dot(e1), (P.row(i).transpose() - o0).dot(e2);
    return Q;
  };
  std::sort(sa.begin(), sa.end(), [&](auto a, auto b) { return level(a->planePoint) < level(b->planePoint); });

  // Base level and apex levels: long-axis ends and tips, else from the SA stack.
  std::vector<double> ends, epiTips, endoTips, gaps;
  for (const auto& s : slices)
    if (s.role == SliceRole::LA)
      for (const Eigen::MatrixX3d* c : {&s.endo, &s.epi}) {
        if (c->rows() < 3)
          continue;
        ends.push_back(level(c->row(0).transpose()));
        ends.push_back(level(c->row(c->rows() - 1).transpose()));
        double tip = 1e300;
        for (Eigen::Index i = 0; i < c->rows(); ++i)
          tip = std::min(tip, level(c->row(i).transpose()));
        (c == &s.epi ? epiTips : endoTips).push_back(tip);
      }
  for (std::size_t i = 1; i < sa.size(); ++i)
    gaps.push_back(level(sa[i]->planePoint) - level(sa[i - 1]->planePoint));
  const double gap = median(gaps);
  const double top = level(sa.back()->planePoint);
  const double base = ends.empty() ? top : std::max(top, median(ends));

  // In-plane grid over the epicardia, with a margin.
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const SliceContours* s : sa) {
    const Eigen::MatrixX2d Q = inPlane(s->epi);
    lo = lo.cwiseMin(Q.colwise().minCoeff().transpose());
    hi = hi.cwiseMax(Q.colwise().maxCoeff().transpose());
  }
  const double h = o.voxel, margin = 3.0;
  lo.array() -= margin;
  hi.array() += margin;
  const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / h)) + 1;
  const int ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / h)) + 1;

  auto wall = [&](bool endo, const std::vector<double>& tips) {
    WallVolume w;
    for (const SliceContours* s : sa) {
      const Eigen::MatrixX3d& P = endo ? s->endo : s->epi;
      if (P.rows() < 3)
        continue;
      const Eigen::MatrixX2d Q = inPlane(P);
      std::vector<float> img(static_cast<std::size_t>(nx) * ny);
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
          img[static_cast<std::size_t>(j) * nx + i] =
              static_cast<float>(signedDistance(Q, {lo.x() + i * h, lo.y() + j * h}));
      w.levels.push_back(level(s->planePoint));
      w.images.push_back(std::move(img));
    }
    if (w.levels.empty())
      return w;
    w.depth = -*std::min_element(w.images.front().begin(), w.images.front().end());
    const double tip = tips.empty() ? w.levels.front() - (endo ? 0.5 : 1.0) * gap : *std::min_element(tips.begin(), tips.end());
    w.closeLevel = std::min(tip, w.levels.front() - o.voxel);
    return w;
  };
  const WallVolume epi = wall(false, epiTips), endo = wall(true, endoTips);
  const double bottom = epi.closeLevel - 2.0, upper = base + 2.0;
  const int nz = static_cast<int>(std::ceil((upper - bottom) / h)) + 1;

  auto values = vtkSmartPointer<vtkFloatArray>::New();
  values->SetNumberOfTuples(static_cast<vtkIdType>(nx) * ny * nz);
  vtkIdType id = 0;
  for (int k = 0; k < nz; ++k) {
    const double z = bottom + k * h;
    for (std::size_t p = 0; p < static_cast<std::size_t>(nx) * ny; ++p) {
      double d = std::max(epi.at(p, z), z - base);
      if (!endo.levels.empty())
        d = std::max(d, -endo.at(p, z));
      values->SetValue(id++, static_cast<float>(d));
    }
  }
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(nx, ny, nz);
  img->SetOrigin(0, 0, 0);
  img->SetSpacing(1, 1, 1);
  img->GetPointData()->SetScalars(values);
  auto surf = vtkSmartPointer<vtkFlyingEdges3D>::New();
  surf->SetInputData(img);
  surf->SetValue(0, 0.0);
  surf->ComputeNormalsOff();
  surf->ComputeGradientsOff();
  surf->ComputeScalarsOff();
  auto clean = vtkSmartPointer<vtkCleanPolyData>::New();
  clean->SetInputConnection(surf->GetOutputPort());
  auto tri = vtkSmartPointer<vtkTriangleFilter>::New();
  tri->SetInputConnection(clean->GetOutputPort());
  tri->Update();
  vtkPolyData* pd = tri->GetOutput();
  if (pd->GetNumberOfPoints() < 4 || pd->GetNumberOfPolys() < 4)
    throw Error("model building: the contours enclose no myocardium");
  V.resize(pd->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) {
    const double* q = pd->GetPoint(i);
    V.row(i) = (o0 + (lo.x() + q[0] * h) * e1 + (lo.y() + q[1] * h) * e2 + (bottom + q[2] * h) * n).transpose();
  }
  F.resize(pd->GetNumberOfPolys(), 3);
  auto cells = pd->GetPolys();
  cells->InitTraversal();
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  for (Eigen::Index f = 0; cells->GetNextCell(npts, ids); ++f)
    F.row(f) << static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]);
  double volume = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    volume += V.row(F(f, 0)).dot(V.row(F(f, 1)).cross(V.row(F(f, 2)))) / 6.0;
  if (volume < 0)
    F.col(1).swap(F.col(2));
}

} // namespace tagmesh
