# Cross-module tests: the command's subcommands, and the installed package used from a
# downstream project.
add_subdirectory(Commands)
add_subdirectory(Segmentation)
add_subdirectory(Landmarks)
add_subdirectory(Report)
add_subdirectory(BadInput)
if(TAGMESH_BUILD_FUZZERS)
  add_subdirectory(Fuzz)
endif()

set(downstream_flags "")
if(TAGMESH_SANITIZE)
  set(downstream_flags "-fsanitize=${TAGMESH_SANITIZE}")
endif()
add_test(NAME Install.DownstreamFindPackage
  COMMAND ${CMAKE_COMMAND}
    -DTAGMESH_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DDOWNSTREAM_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Install/downstream
    -DWORK_DIR=${PROJECT_BINARY_DIR}/Testing/install-test
    -DDOWNSTREAM_C_COMPILER=${CMAKE_C_COMPILER} -DDOWNSTREAM_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    "-DDOWNSTREAM_FLAGS=${downstream_flags}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/Install/RunDownstream.cmake)
set_tests_properties(Install.DownstreamFindPackage PROPERTIES TIMEOUT 600)

option(TAGMESH_BUILD_BENCHMARKS "Build the benchmarks (Testing/Benchmarks)" ON)
if(TAGMESH_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif()
