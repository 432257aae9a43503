# The tMRI phantom: a synthetic tagged-MRI study generator with exact ground truth.
# Built as a library so that `tagmesh phantom` and the tests share it.
file(GLOB sources CONFIGURE_DEPENDS src/*.cxx)
add_library(TagMeshPhantom STATIC ${sources})
set_target_properties(TagMeshPhantom PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(TagMeshPhantom PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(TagMeshPhantom PRIVATE -Wall -Wextra)
target_link_libraries(TagMeshPhantom PUBLIC TagMesh::Segmentation TagMesh::Landmarks TagMesh::Deformation
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore Threads::Threads)
vtk_module_autoinit(TARGETS TagMeshPhantom MODULES VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore)

file(GLOB tests CONFIGURE_DEPENDS test/*.cxx)
if(TAGMESH_BUILD_TESTING AND tests)
  tagmesh_add_gtest(TagMeshPhantomTests ${tests})
  target_link_libraries(TagMeshPhantomTests PRIVATE TagMeshPhantom VTK::CommonCore VTK::CommonDataModel
    nlohmann_json::nlohmann_json)
  target_compile_definitions(TagMeshPhantomTests PRIVATE
    TAGMESH_EXE="$<TARGET_FILE:tagmesh>")
endif()
