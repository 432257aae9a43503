# Tests of the tagmesh command's subcommands (exit codes, messages, outputs).
tagmesh_add_gtest(TagMeshCommandTests DeformCommandTest.cxx SegmentCommandTest.cxx LandmarksCommandTest.cxx
  FitCommandTest.cxx VolumeCommandsTest.cxx SculptCommandTest.cxx InterruptTest.cxx)
target_link_libraries(TagMeshCommandTests PRIVATE TagMesh::Deformation TagMesh::Segmentation nlohmann_json::nlohmann_json)
target_compile_definitions(TagMeshCommandTests PRIVATE TAGMESH_EXE="$<TARGET_FILE:tagmesh>")
add_dependencies(TagMeshCommandTests tagmesh)
