cmake_minimum_required(VERSION 3.16)
project(crass VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Cavity filling in point clouds of body scans with Bezier patches")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CRASS_WERROR "Treat compiler warnings as errors" OFF)
option(CRASS_BUILD_TESTS "Build the Catch2 test suites" ON)
option(CRASS_BUILD_TOOLS "Build the command-line tools" ON)
# Sanitizers for CI (.ci/run: address,undefined) and libFuzzer targets (fuzz/, clang):
# both instrument every crass library, and the flags travel with the exported targets,
# so tests, tools and an out-of-tree consumer are built the same way (see
# cmake/CrassTargets.cmake and docs/reliability.md).
set(CRASS_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for every crass target, e.g. address,undefined")
option(CRASS_FUZZ "Build the libFuzzer targets in fuzz/ (clang; implies address,undefined)" OFF)
if(CRASS_FUZZ AND NOT CRASS_SANITIZE)
  set(CRASS_SANITIZE "address,undefined")
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(CrassTargets)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# Debian 12's VTK 9.1 names MPI::MPI_C in the link interface of VTK::mpi without
# finding MPI, and pcl_features drags VTK in through pcl_2d. Nothing in crass links
# VTK::mpi, so an empty stand-in lets the bench link pcl_features.
if(NOT TARGET MPI::MPI_C)
  add_library(MPI::MPI_C INTERFACE IMPORTED)
endif()
find_package(PCL 1.12 REQUIRED COMPONENTS common kdtree search filters features surface)
find_package(yaml-cpp REQUIRED)

add_subdirectory(modules)
if(CRASS_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
# The viewer crass-view (viewer/README.md): optional, built only when VTK 9 and X11 are
# there, so the rest builds without them.
option(CRASS_BUILD_VIEWER "Build the VTK viewer crass-view" ON)
if(CRASS_BUILD_VIEWER)
  find_package(VTK 9 QUIET COMPONENTS CommonCore CommonDataModel CommonExecutionModel
               FiltersCore FiltersSources RenderingCore RenderingOpenGL2 RenderingAnnotation
               RenderingFreeType InteractionStyle IOImage)
  find_package(X11 QUIET)
  if(TARGET VTK::RenderingOpenGL2 AND TARGET VTK::RenderingAnnotation AND TARGET VTK::InteractionStyle
     AND TARGET VTK::IOImage AND TARGET crass::x_display AND TARGET crass::pipeline)
    add_subdirectory(viewer)
  else()
    message(STATUS "crass-view not built: VTK 9 (RenderingOpenGL2, RenderingAnnotation, "
                   "InteractionStyle, IOImage) or X11 not found")
  endif()
endif()
if(CRASS_BUILD_TESTS)
  enable_testing()
endif()
# The Python package (python/, docs/python.md): off by default, on in CI and in
# `pip install .` (pyproject.toml), which builds only it and the libraries it links.
option(CRASS_BUILD_PYTHON "Build the Python module crass (needs Python and nanobind)" OFF)
if(CRASS_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(CRASS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(CRASS_FUZZ)
  add_subdirectory(fuzz)
endif()

# --- install and export -------------------------------------------------------
include(CMakePackageConfigHelpers)
set(CRASS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/crass)
install(EXPORT crassTargets NAMESPACE crass:: DESTINATION ${CRASS_CMAKE_DIR})
configure_package_config_file(cmake/crassConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/crassConfig.cmake INSTALL_DESTINATION ${CRASS_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/crassConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/crassConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/crassConfigVersion.cmake
        DESTINATION ${CRASS_CMAKE_DIR})
