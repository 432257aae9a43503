#!/usr/bin/env bash
# Quick start 1: install what is missing, build, run `tagmesh demo` on ExampleData.
# Usage: bash scripts/demo.sh [OUTPUT_FOLDER]   (default: demo-output)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build
build/Apps/tagmesh demo -o "${1:-demo-output}"
