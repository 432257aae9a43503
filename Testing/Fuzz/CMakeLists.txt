# libFuzzer targets for every parser TagMesh owns (built with TAGMESH_BUILD_FUZZERS, clang,
# together with TAGMESH_SANITIZE=address,undefined). Each runs as the ctest test Fuzz.<name>
# (label `fuzz`) for TAGMESH_FUZZ_SECONDS from the seeds in seeds/<name>/; new inputs go to
# the build folder's corpus, crashes to fuzz-artifacts/. Run: scripts/test-sanitizers.sh.
set(TAGMESH_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz target runs under ctest")
find_package(EXPAT REQUIRED)
set(targets
  StudyManifest:manifest
  ContourTable:contours
  LandmarkTable:landmarks
  ContourMapping:mapping
  MeshFrontDoor:mesh
  FemRoundTrip:fem)
foreach(t IN LISTS targets)
  string(REPLACE ":" ";" parts ${t})
  list(GET parts 0 name)
  list(GET parts 1 seeds)
  add_executable(Fuzz${name} Fuzz${name}.cxx)
  target_compile_options(Fuzz${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(Fuzz${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(Fuzz${name} PRIVATE ${PROJECT_SOURCE_DIR}/Testing/Support)
  target_link_libraries(Fuzz${name} PRIVATE TagMesh::Deformation TagMesh::Landmarks TagMesh::Segmentation EXPAT::EXPAT)
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${seeds})
  set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/fuzz-artifacts/)
  file(MAKE_DIRECTORY ${corpus} ${artifacts})
  add_test(NAME Fuzz.${name}
    COMMAND Fuzz${name} -max_total_time=${TAGMESH_FUZZ_SECONDS} -print_final_stats=1 -rss_limit_mb=4096
      -timeout=20 -artifact_prefix=${artifacts}${name}- ${corpus} ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${seeds})
  set_tests_properties(Fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
