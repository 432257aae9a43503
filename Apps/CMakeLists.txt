# The `tagmesh` command: one thin file per subcommand.
file(GLOB sources CONFIGURE_DEPENDS *.cxx)
add_executable(tagmesh ${sources})
target_compile_options(tagmesh PRIVATE -Wall -Wextra)
target_link_libraries(tagmesh PRIVATE TagMeshPhantom TagMesh::Segmentation TagMesh::Landmarks
  TagMesh::Deformation CLI11::CLI11 nlohmann_json::nlohmann_json
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::IOImage)
# Off-screen views of the fitted mesh for report.html.
vtk_module_autoinit(TARGETS tagmesh MODULES VTK::RenderingCore VTK::RenderingOpenGL2 VTK::IOImage)
target_compile_definitions(tagmesh PRIVATE TAGMESH_EXAMPLE_DATA_DIR="${PROJECT_SOURCE_DIR}/ExampleData")
install(TARGETS tagmesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/ExampleData/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tagmesh/ExampleData)
