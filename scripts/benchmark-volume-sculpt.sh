#!/usr/bin/env bash
# Volumetric Laplacian (100k tets: factor vs re-solve) and texture deformation (1M vertices:
# sculpt with and without the visibility test, mask blurs) benchmarks; docs/volume-deformation.md
# and docs/texture-deformation.md quote them. Usage: bash scripts/benchmark-volume-sculpt.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/configure.sh
cmake --build build --target TagMeshVolumeSculptBenchmarks
build/Testing/Benchmarks/TagMeshVolumeSculptBenchmarks "$@"
