# libFuzzer targets for every parser TagMesh owns (built with TAGMESH_BUILD_FUZZERS, clang,
# together with TAGMESH_SANITIZE=address,undefined). Each runs as the ctest test Fuzz.<name>
# (label `fuzz`) from the seeds in seeds/<name>/ into a fresh corpus in the build folder, with
# a fixed random seed and a fixed number of runs (about 20-30 s each on 2 cores), so that a
# run is repeatable: what CI finds, a developer finds again. Crashes go to fuzz-artifacts/.
# Longer runs: build-asan/Testing/Fuzz/Fuzz<name> -max_total_time=600 <corpus> <seeds>.
set(TAGMESH_FUZZ_RUNS_SCALE 1 CACHE STRING "Multiplier of each fuzz target's number of runs under ctest")
find_package(EXPAT REQUIRED)
# name:seeds:runs (about 25 s each in CI's sanitizer build; executions per second in docs/reliability.md).
# The seed is fixed, so CI repeats the same inputs until a parser changes: longer campaigns are
# run by hand (TAGMESH_FUZZ_RUNS_SCALE, or -max_total_time below).
set(targets
  StudyManifest:manifest:150000
  ContourTable:contours:62500
  LandmarkTable:landmarks:112500
  ContourMapping:mapping:200000
  MeshFrontDoor:mesh:20000
  FemRoundTrip:fem:8750)
foreach(t IN LISTS targets)
  string(REPLACE ":" ";" parts ${t})
  list(GET parts 0 name)
  list(GET parts 1 seeds)
  list(GET parts 2 runs)
  math(EXPR runs "${runs} * ${TAGMESH_FUZZ_RUNS_SCALE}")
  add_executable(Fuzz${name} Fuzz${name}.cxx)
  target_compile_options(Fuzz${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(Fuzz${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(Fuzz${name} PRIVATE ${PROJECT_SOURCE_DIR}/Testing/Support)
  target_link_libraries(Fuzz${name} PRIVATE TagMesh::Deformation TagMesh::Landmarks TagMesh::Segmentation EXPAT::EXPAT)
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${seeds})
  set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/fuzz-artifacts)
  add_test(NAME Fuzz.${name}
    COMMAND sh -c "rm -rf '${corpus}' && mkdir -p '${corpus}' '${artifacts}' && exec \"$0\" \"$@\""
      $<TARGET_FILE:Fuzz${name}> -seed=1 -runs=${runs} -max_total_time=240 -print_final_stats=1 -rss_limit_mb=4096
      -timeout=20 -artifact_prefix=${artifacts}/${name}- ${corpus} ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${seeds})
  set_tests_properties(Fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600)
  if(name STREQUAL "MeshFrontDoor")
    # VTK 9.1's XML reader leaks a few arrays on some malformed files (inside VTK; a one-shot
    # command exits anyway): memory errors stay fatal, leaks are not counted for this target.
    set_tests_properties(Fuzz.${name} PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endif()
endforeach()
