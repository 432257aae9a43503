# Study IO, slice geometry, the stage tables, tag analysis, boundaries and markers.
set(TAGMESH_MODULE_DEPENDS "")
set(TAGMESH_MODULE_ITK_COMPONENTS ITKCommon ITKIOImageBase ITKIOGDCM ITKIONIFTI ITKIOMeta)
# GDCM itself (through ITK): the DICOM header checks and its message switches in ItkImageFiles.cxx.
set(TAGMESH_MODULE_GDCM_LIBRARIES gdcmMSFF)
set(TAGMESH_MODULE_VTK_COMPONENTS "")
set(TAGMESH_MODULE_PACKAGES OpenCV nlohmann_json Eigen3 ZLIB)
set(TAGMESH_MODULE_PUBLIC_LIBRARIES Eigen3::Eigen)
# The ITK filter classes are header templates; their tests instantiate them.
set(TAGMESH_MODULE_TEST_LIBRARIES ITKCommon)
# Only the OpenCV modules used: OpenCV_LIBS would pull opencv_viz and with it VTK rendering.
set(TAGMESH_MODULE_PRIVATE_LIBRARIES opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json ${TAGMESH_MODULE_GDCM_LIBRARIES} ZLIB::ZLIB)
