# Benchmarks (Google Benchmark): not tests, not run by ctest. scripts/benchmark-deformation.sh
# runs them and records peak memory. CGAL (GPL parts, heavy compile) stays in CgalArap.cxx.
find_package(benchmark REQUIRED)
find_package(CGAL REQUIRED)
add_executable(TagMeshDeformationBenchmarks DeformationBenchmark.cxx CgalArap.cxx)
target_include_directories(TagMeshDeformationBenchmarks PRIVATE ${PROJECT_SOURCE_DIR}/Testing/Support)
target_link_libraries(TagMeshDeformationBenchmarks PRIVATE TagMesh::Deformation benchmark::benchmark CGAL::CGAL)
target_compile_definitions(TagMeshDeformationBenchmarks PRIVATE
  TAGMESH_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data" CGAL_EIGEN3_ENABLED)

add_executable(TagMeshSegmentationSweep SegmentationSweep.cxx)
target_link_libraries(TagMeshSegmentationSweep PRIVATE TagMeshPhantom TagMesh::Segmentation)

add_executable(TagMeshVolumeSculptBenchmarks VolumeSculptBenchmark.cxx)
target_link_libraries(TagMeshVolumeSculptBenchmarks PRIVATE TagMesh::Deformation benchmark::benchmark)

# The robustness sweep (`bash scripts/robustness-sweep.sh`): the tagmesh command on seeded
# phantom variants. Twelve shrunken variants run as ctest cases so that no crash comes back.
add_executable(TagMeshRobustnessSweep RobustnessSweep.cxx SweepVariant.cxx SweepScores.cxx ChildProcess.cxx)
target_link_libraries(TagMeshRobustnessSweep PRIVATE TagMeshPhantom TagMesh::Segmentation nlohmann_json::nlohmann_json)
target_compile_definitions(TagMeshRobustnessSweep PRIVATE TAGMESH_EXE="$<TARGET_FILE:tagmesh>")
add_dependencies(TagMeshRobustnessSweep tagmesh)
foreach(k RANGE 0 11)
  add_test(NAME RobustnessSweep.Variant${k}
    COMMAND TagMeshRobustnessSweep --quick --only ${k} --work ${PROJECT_BINARY_DIR}/Testing/sweep-subset)
  set_tests_properties(RobustnessSweep.Variant${k} PROPERTIES TIMEOUT 300 LABELS sweep)
endforeach()

# The fit on defected contours (`TagMeshFitDefectSweep`, docs/fit.md): phantom truth turned
# into what experts hand over, fitted by the tagmesh command, scored against the true surface.
add_executable(TagMeshFitDefectSweep FitDefectSweep.cxx ChildProcess.cxx)
target_link_libraries(TagMeshFitDefectSweep PRIVATE TagMeshPhantom TagMesh::Segmentation nlohmann_json::nlohmann_json)
target_compile_definitions(TagMeshFitDefectSweep PRIVATE TAGMESH_EXE="$<TARGET_FILE:tagmesh>")
add_dependencies(TagMeshFitDefectSweep tagmesh)
