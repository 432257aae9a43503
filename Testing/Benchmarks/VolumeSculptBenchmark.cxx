// Speed of the interactive parts of the volumetric and texture deformations.
//  - Volume Laplacian on a 100,800-tetrahedron slab (Kuhn box 40 x 20 x 21 cubes, ends fixed,
//    a top patch as handle): the factorisation once (baseline) against a re-solve after the
//    handle target changes (what a drag costs), single and bi-Laplacian.
//  - Texture deformation on a 1,002,001-vertex height field (1001 x 1001 grid) seen by a
//    1000 x 1000 window: the whole sculpt (projection, depth buffer, sampling, move) against
//    the same without the visibility test (baseline), and the 20-pass blur of the mask.
// Run: scripts/benchmark-volume-sculpt.sh
#include "tagmesh/deformation/BoxTetMesh.h"
#include "tagmesh/deformation/ScreenMask.h"
#include "tagmesh/deformation/TextureDeformation.h"
#include "tagmesh/deformation/VolumeLaplacianDeformation.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

using namespace tagmesh;

namespace {

struct Slab {
  TetMesh mesh;
  std::vector<int> constrained; ///< handle vertices first
  std::size_t handles = 0;
};

const Slab& slab()
{
  static const Slab s = [] {
    Slab s;
    s.mesh = boxTetMesh({100, 30, 10}, {40, 20, 21});
    std::vector<int> fixed;
    for (Eigen::Index i = 0; i < s.mesh.V.rows(); ++i) {
      const Eigen::Vector3d p = s.mesh.V.row(i);
      if (p.z() > 10 - 1e-9 && std::abs(p.x() - 50) <= 5 && std::abs(p.y() - 15) <= 5)
        s.constrained.push_back(static_cast<int>(i));
      else if (p.x() < 1e-9 || p.x() > 100 - 1e-9)
        fixed.push_back(static_cast<int>(i));
    }
    s.handles = s.constrained.size();
    s.constrained.insert(s.constrained.end(), fixed.begin(), fixed.end());
    return s;
  }();
  return s;
}

Eigen::MatrixX3d targets(const Slab& s, double lift)
{
  Eigen::MatrixX3d t(s.constrained.size(), 3);
  for (std::size_t k = 0; k < s.constrained.size(); ++k)
    t.row(static_cast<Eigen::Index>(k)) = s.mesh.V.row(s.constrained[k]);
  t.col(2).head(static_cast<Eigen::Index>(s.handles)).array() += lift;
  return t;
}

void BM_VolumeFactor(benchmark::State& state)
{
  const Slab& s = slab();
  const auto order = state.range(0) ? LaplacianOrder::Bi : LaplacianOrder::Single;
  for (auto _ : state) {
    VolumeLaplacianDeformation d(s.mesh, s.constrained, order);
    benchmark::DoNotOptimize(&d);
  }
  state.counters["tets"] = static_cast<double>(s.mesh.T.rows());
}

void BM_VolumeResolve(benchmark::State& state)
{
  const Slab& s = slab();
  const auto order = state.range(0) ? LaplacianOrder::Bi : LaplacianOrder::Single;
  const VolumeLaplacianDeformation d(s.mesh, s.constrained, order);
  double lift = 1;
  for (auto _ : state) {
    const Eigen::MatrixX3d V = d.solve(targets(s, lift));
    benchmark::DoNotOptimize(V.data());
    lift += 0.5; // a new handle target every drag step
  }
  state.counters["tets"] = static_cast<double>(s.mesh.T.rows());
}

struct Field {
  TriangleMesh mesh;
  ViewCamera camera;
  FloatImage weights;
};

const Field& field()
{
  static const Field f = [] {
    Field f;
    const int n = 1001;
    f.mesh.V.resize(n * n, 3);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = -50 + 100.0 * i / (n - 1), y = -50 + 100.0 * j / (n - 1);
        f.mesh.V.row(j * n + i) << x, y, 3 * std::sin(0.2 * x) * std::cos(0.15 * y);
      }
    f.mesh.F.resize(2 * (n - 1) * (n - 1), 3);
    int t = 0;
    for (int j = 0; j + 1 < n; ++j)
      for (int i = 0; i + 1 < n; ++i) {
        f.mesh.F.row(t++) << j * n + i, j * n + i + 1, (j + 1) * n + i + 1;
        f.mesh.F.row(t++) << j * n + i, (j + 1) * n + i + 1, (j + 1) * n + i;
      }
    f.camera.position = {0, -120, 160};
    f.camera.focalPoint = {0, 0, 0};
    f.camera.viewUp = {0, 1, 0};
    f.camera.width = f.camera.height = 1000;
    f.weights = blurMask(polygonMask({{300, 300}, {700, 320}, {650, 700}, {330, 650}}, 1000, 1000),
                         MaskBlur::Gaussian, 13, 20);
    return f;
  }();
  return f;
}

void BM_Sculpt(benchmark::State& state)
{
  const Field& f = field();
  TextureDeformationOptions o;
  o.displacement = {0, 0, 5};
  o.visibleOnly = state.range(0) != 0;
  for (auto _ : state) {
    const TextureDeformation r = textureDeformation(f.mesh, f.weights, f.camera, o);
    benchmark::DoNotOptimize(r.mesh.V.data());
  }
  state.counters["vertices"] = static_cast<double>(f.mesh.V.rows());
}

void BM_BlurMask(benchmark::State& state)
{
  const FloatImage mask = polygonMask({{300, 300}, {700, 320}, {650, 700}, {330, 650}}, 1000, 1000);
  const auto blur = static_cast<MaskBlur>(state.range(0));
  for (auto _ : state) {
    const FloatImage w = blurMask(mask, blur, 13, 20);
    benchmark::DoNotOptimize(w.data.data());
  }
  state.SetLabel(maskBlurName(blur));
}

} // namespace

BENCHMARK(BM_VolumeFactor)->Arg(0)->Arg(1)->ArgName("bi")->Unit(benchmark::kSecond)->Iterations(2);
BENCHMARK(BM_VolumeResolve)->Arg(0)->Arg(1)->ArgName("bi")->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Sculpt)->Arg(0)->Arg(1)->ArgName("visible_only")->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_BlurMask)
    ->Arg(static_cast<int>(MaskBlur::Mean))
    ->Arg(static_cast<int>(MaskBlur::Gaussian))
    ->Arg(static_cast<int>(MaskBlur::Median))
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK_MAIN();
