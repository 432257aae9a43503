#!/usr/bin/env bash
# The checking build (CI runs it after the README's test command): clang with AddressSanitizer,
# UndefinedBehaviorSanitizer and libFuzzer coverage, in build-asan/.
#  1. the whole unit and integration suite under an X server, every sanitizer finding fatal;
#     leak checking off in this pass (Mesa's GL driver, loaded and unloaded by VTK's off-screen
#     rendering, leaves allocations LeakSanitizer cannot attribute);
#  2. the same suite without a display (nothing renders) with leak checking on;
#  3. the fuzz targets (ctest label `fuzz`), a fixed number of runs from fixed seeds each.
# Usage: bash scripts/test-sanitizers.sh [--no-fuzz]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
CC=clang CXX=clang++ cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTAGMESH_SANITIZE=address,undefined -DTAGMESH_BUILD_FUZZERS=ON -DTAGMESH_BUILD_BENCHMARKS=OFF \
  -DTAGMESH_TEST_TIMEOUT=1500 >/dev/null
cmake --build build-asan
cd build-asan
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ASAN_OPTIONS=detect_leaks=0:strict_string_checks=1 xvfb-run -a ctest --output-on-failure -j2 -LE fuzz
env -u DISPLAY ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -j2 -LE 'fuzz|display'
if [ "${1:-}" != "--no-fuzz" ]; then
  ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -j2 -L fuzz
fi
