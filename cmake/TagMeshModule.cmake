# tagmesh_module(): the ITK-style module mechanism of TagMesh.
#
# <Module>/module.cmake sets:
#   TAGMESH_MODULE_DEPENDS            other TagMesh modules (linked PUBLIC)
#   TAGMESH_MODULE_ITK_COMPONENTS     ITK modules (linked PRIVATE: no ITK in public headers)
#   TAGMESH_MODULE_VTK_COMPONENTS     VTK modules (linked PUBLIC, autoinit registered)
#   TAGMESH_MODULE_PACKAGES           other find_package() names
#   TAGMESH_MODULE_PUBLIC_LIBRARIES / TAGMESH_MODULE_PRIVATE_LIBRARIES
#   TAGMESH_MODULE_TEST_LIBRARIES     extra libraries of the module's unit tests only
# and the module's sources are <Module>/src/*.cxx, headers <Module>/include/tagmesh/<module>/,
# unit tests <Module>/test/*.cxx (one GoogleTest executable per module).

macro(_tagmesh_read_module_file module)
  foreach(var DEPENDS ITK_COMPONENTS VTK_COMPONENTS PACKAGES PUBLIC_LIBRARIES PRIVATE_LIBRARIES TEST_LIBRARIES)
    set(TAGMESH_MODULE_${var} "")
  endforeach()
  include(${PROJECT_SOURCE_DIR}/${module}/module.cmake)
endmacro()

# Union of the requirements of all modules, so that each package is found once.
function(tagmesh_collect_requirements)
  set(itk "")
  set(vtk "")
  set(pkgs "")
  foreach(module IN LISTS ARGN)
    _tagmesh_read_module_file(${module})
    list(APPEND itk ${TAGMESH_MODULE_ITK_COMPONENTS})
    list(APPEND vtk ${TAGMESH_MODULE_VTK_COMPONENTS})
    list(APPEND pkgs ${TAGMESH_MODULE_PACKAGES})
  endforeach()
  # The phantom and the apps (with the report's views) need these as well.
  list(APPEND itk ITKCommon)
  list(APPEND vtk CommonCore CommonDataModel FiltersCore FiltersGeneral FiltersModeling FiltersVerdict ImagingCore IOXML
    RenderingCore RenderingOpenGL2 IOImage)
  list(APPEND pkgs CLI11)
  foreach(l itk vtk pkgs)
    list(REMOVE_DUPLICATES ${l})
  endforeach()
  set(TAGMESH_ITK_COMPONENTS ${itk} PARENT_SCOPE)
  set(TAGMESH_VTK_COMPONENTS ${vtk} PARENT_SCOPE)
  set(TAGMESH_PACKAGES ${pkgs} PARENT_SCOPE)
endfunction()

macro(tagmesh_find_dependencies)
  message(STATUS "TagMesh needs ITK: ${TAGMESH_ITK_COMPONENTS}; VTK: ${TAGMESH_VTK_COMPONENTS}; ${TAGMESH_PACKAGES}")
  find_package(ITK 5.2 REQUIRED COMPONENTS ${TAGMESH_ITK_COMPONENTS})
  find_package(VTK 9.1 REQUIRED COMPONENTS ${TAGMESH_VTK_COMPONENTS})
  foreach(pkg IN LISTS TAGMESH_PACKAGES)
    find_package(${pkg} REQUIRED)
  endforeach()
  # SuiteSparse CHOLMOD (no CMake package in Debian 12): the sparse Cholesky of the
  # Laplacian systems; Eigen's SimplicialLDLT is the fallback.
  option(TAGMESH_USE_CHOLMOD "Use SuiteSparse CHOLMOD for sparse Cholesky" ON)
  set(TAGMESH_CHOLMOD_TARGET "")
  if(TAGMESH_USE_CHOLMOD)
    find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
    find_library(CHOLMOD_LIBRARY cholmod)
    if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
      add_library(tagmesh_cholmod INTERFACE)
      target_include_directories(tagmesh_cholmod INTERFACE ${CHOLMOD_INCLUDE_DIR})
      target_link_libraries(tagmesh_cholmod INTERFACE ${CHOLMOD_LIBRARY})
      target_compile_definitions(tagmesh_cholmod INTERFACE TAGMESH_HAVE_CHOLMOD)
      install(TARGETS tagmesh_cholmod EXPORT TagMeshTargets)
      set(TAGMESH_CHOLMOD_TARGET tagmesh_cholmod)
      message(STATUS "TagMesh: sparse Cholesky by CHOLMOD (${CHOLMOD_LIBRARY})")
    else()
      message(STATUS "TagMesh: CHOLMOD not found, sparse Cholesky by Eigen SimplicialLDLT")
    endif()
  endif()
endmacro()

function(tagmesh_module module)
  _tagmesh_read_module_file(${module})
  string(TOLOWER ${module} lower)
  set(target TagMesh${module})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${module}/src/*.cxx)
  add_library(${target} ${sources})
  add_library(TagMesh::${module} ALIAS ${target})
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME tagmesh${lower}
    EXPORT_NAME ${module}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/${module}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  foreach(dep IN LISTS TAGMESH_MODULE_DEPENDS)
    target_link_libraries(${target} PUBLIC TagMesh::${dep})
  endforeach()
  if(TAGMESH_MODULE_ITK_COMPONENTS)
    target_link_libraries(${target} PRIVATE ${TAGMESH_MODULE_ITK_COMPONENTS})
  endif()
  if(TAGMESH_MODULE_VTK_COMPONENTS)
    set(vtk_targets "")
    foreach(c IN LISTS TAGMESH_MODULE_VTK_COMPONENTS)
      list(APPEND vtk_targets VTK::${c})
    endforeach()
    target_link_libraries(${target} PUBLIC ${vtk_targets})
    vtk_module_autoinit(TARGETS ${target} MODULES ${vtk_targets})
  endif()
  target_link_libraries(${target}
    PUBLIC ${TAGMESH_MODULE_PUBLIC_LIBRARIES}
    PRIVATE ${TAGMESH_MODULE_PRIVATE_LIBRARIES})

  install(TARGETS ${target} EXPORT TagMeshTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${module}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set_property(GLOBAL APPEND PROPERTY TAGMESH_EXPORTED_MODULES ${module})
  set_property(GLOBAL PROPERTY TAGMESH_MODULE_${module}_DEPENDS "${TAGMESH_MODULE_DEPENDS}")

  file(GLOB tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${module}/test/*.cxx)
  if(TAGMESH_BUILD_TESTING AND tests)
    tagmesh_add_gtest(${target}Tests ${tests})
    target_link_libraries(${target}Tests PRIVATE ${target} ${TAGMESH_MODULE_TEST_LIBRARIES})
  endif()
endfunction()

# One GoogleTest executable; tests are registered one by one with ctest.
function(tagmesh_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/Testing/Support)
  target_compile_definitions(${name} PRIVATE
    TAGMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TAGMESH_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120
    PROPERTIES ENVIRONMENT "TAGMESH_TEST_TMP=${PROJECT_BINARY_DIR}/Testing/tmp" TIMEOUT ${TAGMESH_TEST_TIMEOUT})
endfunction()

function(tagmesh_install_package)
  include(CMakePackageConfigHelpers)
  get_property(modules GLOBAL PROPERTY TAGMESH_EXPORTED_MODULES)
  set(TAGMESH_CONFIG_MODULES ${modules})
  set(deps_block "")
  foreach(m IN LISTS modules)
    get_property(d GLOBAL PROPERTY TAGMESH_MODULE_${m}_DEPENDS)
    string(APPEND deps_block "set(TagMesh_${m}_DEPENDS \"${d}\")\n")
  endforeach()
  set(TAGMESH_CONFIG_MODULE_DEPENDS "${deps_block}")
  set(TAGMESH_CONFIG_ITK_COMPONENTS ${TAGMESH_ITK_COMPONENTS})
  set(TAGMESH_CONFIG_VTK_COMPONENTS ${TAGMESH_VTK_COMPONENTS})
  set(TAGMESH_CONFIG_PACKAGES ${TAGMESH_PACKAGES})
  list(REMOVE_ITEM TAGMESH_CONFIG_PACKAGES CLI11)
  set(cmakedir ${CMAKE_INSTALL_LIBDIR}/cmake/TagMesh)
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/TagMeshConfig.cmake.in
    ${PROJECT_BINARY_DIR}/TagMeshConfig.cmake INSTALL_DESTINATION ${cmakedir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/TagMeshConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(EXPORT TagMeshTargets NAMESPACE TagMesh:: DESTINATION ${cmakedir})
  install(FILES ${PROJECT_BINARY_DIR}/TagMeshConfig.cmake
    ${PROJECT_BINARY_DIR}/TagMeshConfigVersion.cmake DESTINATION ${cmakedir})
endfunction()
