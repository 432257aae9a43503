#!/usr/bin/env bash
# Regenerates ExampleData (on purpose only: the ExampleData test checks that the committed
# files are exactly what these commands produce).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build --target tagmesh
rm -rf ExampleData/study
build/Apps/tagmesh phantom -o ExampleData/study --seed 1 --slab-profile quarters
build/Apps/tagmesh generic-model -o ExampleData/lv_model.vtp --vertices 2800
