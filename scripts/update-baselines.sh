#!/usr/bin/env bash
# Regenerates the image regression baselines (Testing/Data/Baseline) from the current build,
# on purpose only: the tests never write them. Review the new pictures before committing.
# Usage: bash scripts/update-baselines.sh   (after a build in build/)
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(mktemp -d)
run() { if [ -n "${DISPLAY:-}" ]; then "$@"; else xvfb-run -a "$@"; fi; }
run build/Apps/tagmesh -q fit --contours ExampleData/study/truth/contours.csv --no-fem -o "$out/fit"
build/Apps/tagmesh -q segment ExampleData/study --no-markers -o "$out/seg"
mkdir -p Testing/Data/Baseline
for v in anterior lateral base; do cp "$out/fit/views/$v.png" "Testing/Data/Baseline/fit_$v.png"; done
for s in SA04_f00 LA01_f00; do cp "$out/seg/slices/$s.png" "Testing/Data/Baseline/seg_$s.png"; done
rm -rf "$out"
echo "baselines written to Testing/Data/Baseline; review them, then commit"
