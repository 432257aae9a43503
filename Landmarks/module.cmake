# Contour sampling, model slicing, landmark pairing, models from dense contour stacks.
set(TAGMESH_MODULE_DEPENDS Segmentation)
set(TAGMESH_MODULE_ITK_COMPONENTS "")
set(TAGMESH_MODULE_VTK_COMPONENTS CommonCore CommonDataModel FiltersCore)
set(TAGMESH_MODULE_PACKAGES Eigen3 nlohmann_json)
set(TAGMESH_MODULE_PUBLIC_LIBRARIES Eigen3::Eigen)
set(TAGMESH_MODULE_PRIVATE_LIBRARIES nlohmann_json::nlohmann_json)
