#!/usr/bin/env bash
# Deformation benchmarks (docs/deformation.md): the 4-filter framework against VTK TPS and
# CGAL ARAP on ../shared/data/LV_boundary.vtk, then the scaling runs, each size in its own
# process so that its peak memory is recorded. Usage: bash scripts/benchmark-deformation.sh [--quick]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/configure.sh
cmake --build build --target TagMeshDeformationBenchmarks
bench=build/Testing/Benchmarks/TagMeshDeformationBenchmarks
"$bench" --benchmark_filter='BM_(FourFilter|FourFilterWithPass1|ThinPlateSpline|CgalArap)/'
sizes="2 6 19"
[ "${1:-}" = "--quick" ] && sizes="2 6"
for k in $sizes; do
  /usr/bin/time -f "peak memory: %M KB" "$bench" --benchmark_filter="BM_Scaling/$k/"
done
