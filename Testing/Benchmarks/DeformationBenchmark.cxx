// Deformation benchmarks on ../shared/data/LV_boundary.vtk (the original method's 2833-vertex
// generic model) with 270 landmark pairs of a known smooth deformation (seed 2024):
// the 4-filter framework against VTK's thin-plate spline and CGAL's ARAP, then the
// framework's stages on the model subdivided to about 10k, 100k and 1M vertices.
// Accuracy and quality are reported as counters beside the times.
// Run: scripts/benchmark-deformation.sh (also records peak memory per size).
#include "CgalArap.h"

#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/SurfaceDistance.h"
#include "tagmesh/deformation/SurfaceFit.h"
#include "tagmesh/deformation/ThinPlateSpline.h"
#include "tagmesh/deformation/TriangleQuality.h"
#include "tagmesh/test/LandmarkCase.h"
#include "tagmesh/test/Subdivide.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <malloc.h>
#include <map>

using namespace tagmesh;

namespace {

struct Case {
  TriangleMesh model;
  test::LandmarkCase landmarks;
  PreparedModel prepared;
  SurfaceFitOptions options;
};

const Case& lvCase(int subdivision)
{
  static std::map<int, Case> cache;
  auto it = cache.find(subdivision);
  if (it != cache.end())
    return it->second;
  Case c;
  const std::filesystem::path p = std::filesystem::path(TAGMESH_SHARED_DATA_DIR) / "LV_boundary.vtk";
  c.model = test::subdivide(readTriangleMesh(p), subdivision);
  c.landmarks = test::makeLandmarkCase(c.model, 270, 2024);
  // About 40 pass-1 anchors whatever the size, as on the original model.
  c.options.pass1Stride = std::max<int>(70, static_cast<int>(c.model.V.rows() / 40));
  c.prepared = prepareSurfaceFit(c.model, c.options);
  return cache.emplace(subdivision, std::move(c)).first->second;
}

void report(benchmark::State& state, const TriangleMesh& result, const TriangleMesh& truth)
{
  const SurfaceDistanceStats d = surfaceDistance(result, truth);
  const QualityStats q = qualityStats(radiusRatios(result));
  state.counters["dist_mean_mm"] = d.mean;
  state.counters["hausdorff_mm"] = d.hausdorff;
  state.counters["quality_mean"] = q.mean;
  state.counters["quality_min"] = q.min;
}

void BM_FourFilter(benchmark::State& state)
{
  const Case& c = lvCase(1);
  SurfaceFit fit;
  for (auto _ : state)
    benchmark::DoNotOptimize(fit = fitSurface(c.prepared, c.landmarks.modelLandmarks, c.landmarks.imageLandmarks, c.options));
  report(state, fit.fitted, c.landmarks.truth);
}

void BM_FourFilterWithPass1(benchmark::State& state)
{
  const Case& c = lvCase(1);
  SurfaceFit fit;
  for (auto _ : state)
    benchmark::DoNotOptimize(fit = fitSurface(c.model, c.landmarks.modelLandmarks, c.landmarks.imageLandmarks, c.options));
  report(state, fit.fitted, c.landmarks.truth);
}

void BM_ThinPlateSpline(benchmark::State& state)
{
  // On the pass-1 mesh, as the original comparison did (pass 1 prepared, not timed).
  const Case& c = lvCase(1);
  const SurfaceFit fit = fitSurface(c.prepared, c.landmarks.modelLandmarks, c.landmarks.imageLandmarks, c.options);
  const Eigen::MatrixX3d source = surfacePointPositions(fit.landmarks, c.prepared.pass1);
  TriangleMesh out;
  for (auto _ : state)
    benchmark::DoNotOptimize(out = thinPlateSplineWarp(c.prepared.pass1, source, c.landmarks.imageLandmarks));
  report(state, out, c.landmarks.truth);
}

void BM_CgalArap(benchmark::State& state)
{
  // Same input as LSD (the aligned pass-1 mesh) and the landmarks' nearest vertices as
  // controls, 5 iterations, preprocessing included.
  const Case& c = lvCase(1);
  const SurfaceFit fit = fitSurface(c.prepared, c.landmarks.modelLandmarks, c.landmarks.imageLandmarks, c.options);
  std::vector<int> controls;
  for (const SurfacePoint& p : fit.landmarks) {
    const Eigen::Vector3d q = surfacePointPositions({p}, fit.aligned).row(0).transpose();
    int best = fit.aligned.F(p.triangle, 0);
    for (int k = 1; k < 3; ++k)
      if ((fit.aligned.V.row(fit.aligned.F(p.triangle, k)).transpose() - q).norm() <
          (fit.aligned.V.row(best).transpose() - q).norm())
        best = fit.aligned.F(p.triangle, k);
    controls.push_back(best);
  }
  TriangleMesh out = fit.aligned;
  for (auto _ : state)
    benchmark::DoNotOptimize(out.V = bench::cgalArapDeform(fit.aligned, controls, c.landmarks.imageLandmarks, 5));
  report(state, out, c.landmarks.truth);
}

void BM_Scaling(benchmark::State& state)
{
  const int k = static_cast<int>(state.range(0));
  const Case& c = lvCase(k);
  SurfaceFit fit;
  for (auto _ : state)
    fit = fitSurface(c.model, c.landmarks.modelLandmarks, c.landmarks.imageLandmarks, c.options);
  state.counters["vertices"] = static_cast<double>(c.model.V.rows());
  state.counters["lso1_s"] = fit.secondsPass1;
  state.counters["global_s"] = fit.secondsGlobal;
  state.counters["lsd_s"] = fit.secondsLsd;
  state.counters["lso2_s"] = fit.secondsPass2;
}

} // namespace

BENCHMARK(BM_FourFilter)->Unit(benchmark::kMillisecond)->MinTime(2.0)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_FourFilterWithPass1)->Unit(benchmark::kMillisecond)->MinTime(2.0)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_ThinPlateSpline)->Unit(benchmark::kMillisecond)->MinTime(2.0)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_CgalArap)->Unit(benchmark::kMillisecond)->MinTime(2.0)->Repetitions(5)->ReportAggregatesOnly(true);
// Subdivision 2, 6, 19: about 11k, 102k and 1.02M vertices; one fit each.
BENCHMARK(BM_Scaling)->Arg(2)->Arg(6)->Arg(19)->Unit(benchmark::kSecond)->Iterations(1);

int main(int argc, char** argv)
{
  // As in the tagmesh command: keep freed factorisation memory in the heap.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  if (!std::filesystem::exists(std::filesystem::path(TAGMESH_SHARED_DATA_DIR) / "LV_boundary.vtk")) {
    std::fprintf(stderr, "deformation benchmarks need ../shared/data/LV_boundary.vtk\n");
    return 2;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
