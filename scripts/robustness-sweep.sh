#!/usr/bin/env bash
# The robustness sweep (docs/segmentation.md, "Robustness sweep"): `tagmesh phantom`, `segment`
# and `fit` on seeded phantom variants, as a user runs them. Not a test: 100 variants take
# about an hour on two cores. The tagmesh command and its libraries are copied first, so that
# rebuilding while the sweep runs does not change what it measures.
# Usage: bash scripts/robustness-sweep.sh [WORK_DIR] [sweep options, e.g. --runs 100 --jobs 2]
set -euo pipefail
cd "$(dirname "$0")/.."
work=${1:-sweep-output}
shift || true
bash scripts/configure.sh
cmake --build build --target tagmesh TagMeshRobustnessSweep
mkdir -p "$work/bin"
work=$(cd "$work" && pwd)
cp build/Apps/tagmesh build/Testing/Benchmarks/TagMeshRobustnessSweep "$work/bin/"
cp -P build/*.so* "$work/bin/"
LD_LIBRARY_PATH="$work/bin${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
  "$work/bin/TagMeshRobustnessSweep" --tagmesh "$work/bin/tagmesh" --work "$work" "$@"
