#!/usr/bin/env bash
# Quick start 1: install what is missing, build, run `tagmesh demo` on ExampleData.
# Usage: bash scripts/demo.sh [OUTPUT_FOLDER]   (default: demo-output)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/configure.sh
cmake --build build
# The report's views of the fitted mesh are rendered off-screen on an X display: use a virtual
# one when there is none.
if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
  xvfb-run -a build/Apps/tagmesh demo -o "${1:-demo-output}"
else
  build/Apps/tagmesh demo -o "${1:-demo-output}"
fi
