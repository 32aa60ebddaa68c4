# Reeb_skeleton: Reeb graphs, enhanced topological skeletons, segmentations
# and feature classification on triangle meshes, as a header-only C++17
# package in the style of CGAL.
cmake_minimum_required(VERSION 3.16)
project(Reeb_skeleton VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(REEB_SKELETON_CCACHE ccache)
if(REEB_SKELETON_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER) # a launcher the user gives wins
  set(CMAKE_CXX_COMPILER_LAUNCHER ${REEB_SKELETON_CCACHE})
endif()

option(REEB_SKELETON_BUILD_EXAMPLES   "Build the examples"               ON)
option(REEB_SKELETON_BUILD_TOOLS      "Build the reeb_skeleton program"  ON)
option(REEB_SKELETON_BUILD_BENCHMARKS "Define the benchmarks (built by the `benchmarks` target, not by `all`)" ON)
option(REEB_SKELETON_BUILD_FUZZERS    "Build the libFuzzer targets (clang)" OFF)

include(GNUInstallDirs)

# CTest must come before CGAL: CGAL's config turns BUILD_TESTING off otherwise.
include(CTest)

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(TBB QUIET)
include(cmake/check_targets.cmake)

add_library(Reeb_skeleton INTERFACE)
add_library(Reeb_skeleton::Reeb_skeleton ALIAS Reeb_skeleton)
target_include_directories(Reeb_skeleton INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(Reeb_skeleton INTERFACE cxx_std_17)
target_link_libraries(Reeb_skeleton INTERFACE CGAL::CGAL Eigen3::Eigen Boost::graph)
target_compile_definitions(Reeb_skeleton INTERFACE CGAL_EIGEN3_ENABLED)

# The IO component (io/include/Reeb_skeleton/IO/): mesh files with named
# errors, and the writers of the program's outputs.  A separate target so
# that no algorithm header can include it: the algorithms take meshes, not files.
add_library(Reeb_skeleton_IO INTERFACE)
add_library(Reeb_skeleton::IO ALIAS Reeb_skeleton_IO)
set_target_properties(Reeb_skeleton_IO PROPERTIES EXPORT_NAME IO)
target_include_directories(Reeb_skeleton_IO INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/io/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(Reeb_skeleton_IO INTERFACE Reeb_skeleton)

# Where the data of the project live; tests and benchmarks read them.
set(REEB_SKELETON_DATA_DIR   "${CMAKE_CURRENT_SOURCE_DIR}/data")
# The collection sits next to the main checkout; a git worktree under
# wt/NAME is one level deeper.
set(_reeb_skeleton_shared_default "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data")
if(NOT EXISTS "${_reeb_skeleton_shared_default}" AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/../../shared/data")
  get_filename_component(_reeb_skeleton_shared_default "${CMAKE_CURRENT_SOURCE_DIR}/../../shared/data" ABSOLUTE)
endif()
set(REEB_SKELETON_SHARED_DIR "${_reeb_skeleton_shared_default}"
    CACHE PATH "Collection of test meshes made by others (optional)")

if(REEB_SKELETON_BUILD_TOOLS)
  # The program's command line (CLI11) and JSON output (nlohmann-json);
  # found here so that the tests of the program see them too.
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  add_subdirectory(tools)
endif()
if(REEB_SKELETON_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(BUILD_TESTING)
  add_subdirectory(test)
endif()
if(REEB_SKELETON_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
if(REEB_SKELETON_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# ---- installation: headers + CMake package config -------------------------
include(CMakePackageConfigHelpers)
install(DIRECTORY include/Reeb_skeleton io/include/Reeb_skeleton DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Reeb_skeleton Reeb_skeleton_IO EXPORT Reeb_skeletonTargets)
install(EXPORT Reeb_skeletonTargets NAMESPACE Reeb_skeleton::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Reeb_skeleton)
configure_package_config_file(cmake/Reeb_skeletonConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Reeb_skeletonConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Reeb_skeleton)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Reeb_skeletonConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Reeb_skeletonConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Reeb_skeletonConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Reeb_skeleton)

# ---- the manual: `cmake --build build --target doc` (Doxygen) --------------
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(DOXYGEN_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/doc)
  configure_file(doc/Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(doc
    COMMAND ${CMAKE_COMMAND} -E make_directory ${DOXYGEN_OUTPUT_DIR}
    COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
    COMMAND ${CMAKE_COMMAND} -DLOG=${DOXYGEN_OUTPUT_DIR}/warnings.log -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_doxygen_log.cmake
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Doxygen manual in ${DOXYGEN_OUTPUT_DIR}/html (warnings are errors)")
endif()
