#!/usr/bin/env bash
# The release build folder every script builds in (build/). A unity build: our translation
# units compiled in batches of 8 share the parsing and template instantiations of Eigen, VTK
# and OpenCV, which halves a clean build on two cores (docs/reliability.md, "Cost in CI").
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=8 >/dev/null
