# Installs the TagMesh build tree into a prefix, then configures, builds and runs a tiny
# downstream project that uses find_package(TagMesh COMPONENTS Deformation).
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${TAGMESH_BINARY_DIR} --prefix ${prefix}
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
if(NOT EXISTS ${prefix}/lib/cmake/TagMesh/TagMeshConfig.cmake)
  message(FATAL_ERROR "installed tree has no lib/cmake/TagMesh/TagMeshConfig.cmake")
endif()
# The same compilers (and sanitizers) as the TagMesh build being tested.
execute_process(COMMAND ${CMAKE_COMMAND} -S ${DOWNSTREAM_SOURCE_DIR} -B ${WORK_DIR}/build
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=${DOWNSTREAM_C_COMPILER}
  -DCMAKE_CXX_COMPILER=${DOWNSTREAM_CXX_COMPILER} "-DCMAKE_CXX_FLAGS=${DOWNSTREAM_FLAGS}"
  "-DCMAKE_EXE_LINKER_FLAGS=${DOWNSTREAM_FLAGS}" RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring the downstream project failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the downstream project failed (${rc})")
endif()
execute_process(COMMAND ${WORK_DIR}/build/downstream ${WORK_DIR}/cube.vtp RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "the downstream program failed (${rc})")
endif()
