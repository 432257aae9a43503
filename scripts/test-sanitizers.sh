#!/usr/bin/env bash
# The checking build (CI runs it after the README's test command): clang with AddressSanitizer,
# UndefinedBehaviorSanitizer and libFuzzer coverage, in build-asan/.
#  1. the unit and integration suite under an X server, every sanitizer finding fatal, leak
#     checking on. Mesa's GL driver is preloaded so that it stays resident: VTK's off-screen
#     rendering loads and unloads it, and LeakSanitizer cannot attribute (or suppress) what an
#     unloaded library still held. Twenty-two long tests are left out of this pass: each repeats, at a
#     size ASan makes take minutes, code paths other tests run, or (the install check) builds
#     a downstream project that sanitizers add nothing to (docs/reliability.md). The tests of
#     the tet mesh of ExampleData's model run in one process beside the pass.
#  2. the fuzz targets (ctest label `fuzz`), a fixed number of runs from fixed seeds each.
# Usage: bash scripts/test-sanitizers.sh [--no-fuzz]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# Line tables are all a sanitizer report needs for its stack (file:line), and build faster;
# unity batches of 16 parse the heavy headers less often than 8 (a clean build 9.0 min, not 10.2).
lines='-O2 -gline-tables-only -DNDEBUG'
CC=clang CXX=clang++ cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="$lines" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$lines" \
  -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=16 \
  -DTAGMESH_SANITIZE=address,undefined -DTAGMESH_BUILD_FUZZERS=ON -DTAGMESH_BUILD_BENCHMARKS=OFF \
  -DTAGMESH_TEST_TIMEOUT=1500 >/dev/null
cmake --build build-asan
gl_driver=$(ls /usr/lib/*/dri/swrast_dri.so 2>/dev/null | head -n 1 || true)
if [ -z "$gl_driver" ]; then
  echo "test-sanitizers: Mesa's swrast_dri.so not found (package libgl1-mesa-dri)" >&2
  exit 1
fi
long='^(ExampleData\.IsWhatThePhantomProducesForItsRecordedOptions|FitCommand\.TwiceGivesByteIdenticalOutputs'
long+='|Interrupt\.KilledFitLeavesNoPartialFiles|BuildModel\.DenseStackGivesAClosedAccurateWellShapedModel'
long+='|SegmentCommand\.AnApicalWallIsNotTheTailOfTheCavityEdge|SegmentCommand\.ASeedOrClickedPointsAreNeverWorseThanAutomatic'
long+='|SegmentCommand\.ExpertContoursAreKeptAtTheirFrameAndCarriedToEndSystole|SegmentCommand\.ExpertLongAxisAndApicalEpicardiumOnlyContoursAreKept'
long+='|SegmentCommand\.SlicesOnTheWrongStructureAreNamedUnsure|FitCommand\.UnsureSlicesAreLeftOutOfTheFitAndNamed'
long+='|SegmentationAccuracy\.PhantomStudyMeetsTheAcceptanceBounds|Install\.DownstreamFindPackage'
long+='|ContourDefects\.TheFitCorrectsTheShiftsAndBeatsTheBaselines|ContourDefects\.LongAxisPiecesArePairedPieceByPiece'
long+='|FitCommand\.AShortAxisStackAloneIsShiftedOntoItsCentreLine|FitCommand\.TheOriginalMethodsModelIsFittedWithItsRotationsReestimated'
long+='|SegmentCommand\.WritesTablesPointSetAndPictures|FitCommand\.TrueContoursFitTheTrueSurface'
long+='|ApicalCap\.TheStacksLastSliceGetsItsDiskOfMyocardiumAndItsMarkers|SegmentCommand\.BasalFramesWhoseWallHasNotDarkenedAreKept'
long+='|FitCommand\.CrossValidationLeavesEachShortAxisSliceOut|ApicalCap\.FramesThatShowTheCavitysTipCountTowardsTheCap'
long+='|AboveTheBase\.TheFramesHalfPastTheBaseBesideTheRunLeftOutAreLeftOutToo'
long+='|EndocardialMarkerMargin\.MarkersWithinItAreMoreOftenFalseAndLeavingThemOutRaisesPrecision'
long+='|EndDiastolicMarkers\.AreBornInTheWallWrittenAndFindEveryCrossingWellInsideIt)$'
# The tests of the tet mesh of ExampleData's model run in one process, beside ctest: each
# process meshes the model anew, 35-40 s under ASan, so one process saves five meshings.
tets='TetMeshing.*:TetLaplacian.*:VolumeLaplacianDeformation.AffineBoundaryGivesTheAffineInterior:FemExport.*'
cd build-asan
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1 ./TagMeshDeformationTests --gtest_filter="$tets" \
  > Testing/tet-tests.log 2>&1 &
tet_pid=$!
LD_PRELOAD="$gl_driver" ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1 \
  xvfb-run -a ctest --output-on-failure -j2 -LE fuzz -E "$long|^(TetMeshing\.|TetLaplacian\.|FemExport\.|VolumeLaplacianDeformation\.AffineBoundaryGivesTheAffineInterior$)"
if ! wait "$tet_pid"; then
  cat Testing/tet-tests.log
  echo "test-sanitizers: the tet mesh tests failed (build-asan/Testing/tet-tests.log)" >&2
  exit 1
fi
tail -n 1 Testing/tet-tests.log
if [ "${1:-}" != "--no-fuzz" ]; then
  ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -j2 -L fuzz
fi
