# The segmentation stage scored against the phantom's ground truth (ExampleData/study/truth).
tagmesh_add_gtest(TagMeshSegmentationAccuracyTests SegmentationAccuracyTest.cxx InitialContoursTest.cxx
                  AboveTheBaseTest.cxx ApicalCapStudyTest.cxx EndocardialMarkerMarginTest.cxx
                  EndDiastolicMarkersTest.cxx)
target_link_libraries(TagMeshSegmentationAccuracyTests PRIVATE TagMesh::Segmentation TagMeshPhantom)
