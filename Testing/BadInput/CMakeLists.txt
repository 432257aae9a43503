# The bad-input suite: every reader and subcommand fed broken files, tables, DICOM and
# options; each case must exit 2 with one line naming what is wrong and leave the output
# folder as it was. One ctest test per case (BadInput/Case.Refused/<name>).
tagmesh_add_gtest(TagMeshBadInputTests BadInputTest.cxx BadInputCases.cxx)
target_link_libraries(TagMeshBadInputTests PRIVATE TagMesh::Deformation TagMesh::Segmentation)
target_compile_definitions(TagMeshBadInputTests PRIVATE TAGMESH_EXE="$<TARGET_FILE:tagmesh>")
add_dependencies(TagMeshBadInputTests tagmesh)
