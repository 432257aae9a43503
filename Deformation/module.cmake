# Mesh IO and measures, global/LSO/LSD deformation, TPS, quality, volumetric methods.
set(TAGMESH_MODULE_DEPENDS Segmentation)
set(TAGMESH_MODULE_ITK_COMPONENTS "")
set(TAGMESH_MODULE_VTK_COMPONENTS CommonCore CommonDataModel IOXML IOLegacy IOGeometry IOPLY FiltersCore CommonTransforms CommonExecutionModel)
set(TAGMESH_MODULE_PACKAGES Eigen3 OpenCV CGAL)
set(TAGMESH_MODULE_PUBLIC_LIBRARIES Eigen3::Eigen)
# CGAL (header-only, heavy templates) only in IsotropicRemeshing.cxx, SurfaceFolds.cxx and the tet meshing.
set(TAGMESH_MODULE_PRIVATE_LIBRARIES ${TAGMESH_CHOLMOD_TARGET} opencv_core opencv_imgproc opencv_imgcodecs CGAL::CGAL)
# vtkCamera (RenderingCore): the reference of the camera projection test; OpenCV writes its colour mask.
set(TAGMESH_MODULE_TEST_LIBRARIES VTK::FiltersVerdict VTK::RenderingCore EXPAT::EXPAT opencv_core opencv_imgcodecs)
