# Landmarks against the phantom's exact anatomy, on ExampleData's generic model and on the
# original method's model (../shared/data, skipped when absent).
tagmesh_add_gtest(TagMeshLandmarkAcceptanceTests LandmarkAcceptanceTest.cxx BuildModelTest.cxx StackPlacementTest.cxx)
target_link_libraries(TagMeshLandmarkAcceptanceTests PRIVATE TagMeshPhantom TagMesh::Landmarks TagMesh::Deformation)
