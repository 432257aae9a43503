cmake_minimum_required(VERSION 3.16)
# C is required: Debian's VTK configuration probes C compilers.
project(TagMesh VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build the TagMesh modules as shared libraries" ON)
option(TAGMESH_BUILD_TESTING "Build TagMesh tests" ON)

# Checking builds, each in its own build folder (scripts/test-sanitizers.sh):
# TAGMESH_SANITIZE=address,undefined instruments every target; TAGMESH_BUILD_FUZZERS (clang)
# adds libFuzzer coverage to the parsers and builds Testing/Fuzz (ctest label `fuzz`).
set(TAGMESH_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")
set(TAGMESH_TEST_TIMEOUT 300 CACHE STRING "Seconds a test may run (raise it for sanitizer builds)")
option(TAGMESH_BUILD_FUZZERS "Build the libFuzzer targets of Testing/Fuzz (clang only)" OFF)
if(TAGMESH_SANITIZE)
  add_compile_options(-fsanitize=${TAGMESH_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${TAGMESH_SANITIZE})
endif()
if(TAGMESH_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TAGMESH_BUILD_FUZZERS needs clang (libFuzzer): configure with CXX=clang++ CC=clang")
endif()

include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TagMeshModule)

# Modules in dependency order. Each module.cmake declares what it needs;
# tagmesh_collect_requirements() gathers the union so each package is found once.
set(TAGMESH_MODULES Segmentation Landmarks Deformation)
tagmesh_collect_requirements(${TAGMESH_MODULES})
tagmesh_find_dependencies()
find_package(Threads REQUIRED)

configure_file(cmake/Version.h.in ${PROJECT_BINARY_DIR}/include/tagmesh/segmentation/Version.h @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/include/tagmesh/segmentation/Version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tagmesh/segmentation)

if(TAGMESH_BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(EXPAT REQUIRED) # tests read .feb files back with an XML parser
  include(GoogleTest)
endif()

foreach(module IN LISTS TAGMESH_MODULES)
  tagmesh_module(${module})
endforeach()

# ITK 5.2 brings its own copy of Eigen: the translation units that include ITK headers are
# compiled alone in a unity build (CMAKE_UNITY_BUILD, scripts/test.sh), never beside ours.
set_source_files_properties(Segmentation/src/ItkImageFiles.cxx Segmentation/test/ItkFiltersTest.cxx
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# Debian's ITK 5.2 recognises GCC only (itk_compiler_detection.h); under clang (the fuzzing
# build) the translation units that include ITK headers present themselves as GCC 9.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(TAGMESH_ITK_UNDER_CLANG -U__clang__ -fgnuc-version=9.0 -Wno-builtin-macro-redefined)
  set_source_files_properties(Segmentation/src/ItkImageFiles.cxx Segmentation/test/ItkFiltersTest.cxx
    PROPERTIES COMPILE_OPTIONS "${TAGMESH_ITK_UNDER_CLANG}")
endif()

# libFuzzer's coverage goes only where the fuzz targets parse (Testing/Fuzz): on every
# target it made the whole sanitizer suite a quarter slower (CGAL's meshing, docs/reliability.md).
if(TAGMESH_BUILD_FUZZERS)
  set_source_files_properties(
    Segmentation/src/CsvTable.cxx Segmentation/src/ContourTable.cxx Segmentation/src/LandmarkTable.cxx
    Segmentation/src/StudyManifest.cxx Landmarks/src/ExternalContours.cxx Landmarks/src/SliceContours.cxx
    Deformation/src/MeshIO.cxx Deformation/src/MeshFileChecks.cxx Deformation/src/ObjReader.cxx
    Deformation/src/PlyReader.cxx Deformation/src/SurfaceValidation.cxx Deformation/src/FemExport.cxx
    Deformation/src/LandmarkEmbedding.cxx
    PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()

add_subdirectory(Testing/Phantom)
add_subdirectory(Apps)
if(TAGMESH_BUILD_TESTING)
  add_subdirectory(Testing)
endif()

tagmesh_install_package()
