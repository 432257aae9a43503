#!/usr/bin/env bash
# Quick start 2: build and run the whole test suite (ctest). Rendering tests need an X
# server, so the suite runs under xvfb-run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/configure.sh
cmake --build build
cd build
xvfb-run -a ctest --output-on-failure -j2
