# How the tests and the examples are compiled: they are most of the build
# (about 30 CGAL translation units) and run for seconds, so they are built
# for compile time, not for speed.  The program and the benchmarks keep the
# build type's flags (-O3 in Release): their speed is what users measure.
#
# - REEB_SKELETON_CHECK_OPTIMIZATION: the optimisation flag of the tests and
#   examples in optimised builds (default -O1: a quarter less compile time
#   than -O3; the suite still runs in seconds).  Empty keeps the build type's.
# - REEB_SKELETON_PRECOMPILED_HEADERS: the third-party headers every such
#   translation unit parses (CGAL's kernel, Surface_mesh, Polyhedron_3, the
#   BGL layer, Eigen; Catch2 for the tests), about 7 s of CPU each, are
#   compiled once per kind and reused by every target of that kind.  Only
#   third-party headers: a test may define one of the package's macros
#   (REEB_SKELETON_CHECK_SWEEP_INVARIANTS) before it includes the package.

set(REEB_SKELETON_CHECK_OPTIMIZATION "-O1" CACHE STRING
    "Optimisation flag of the tests and examples in Release/RelWithDebInfo builds (empty: the build type's)")
option(REEB_SKELETON_PRECOMPILED_HEADERS "Precompile the third-party headers of the tests and examples" ON)

set(REEB_SKELETON_THIRD_PARTY_HEADERS
  <algorithm> <array> <cmath> <functional> <iostream> <limits> <map> <memory> <numeric>
  <string> <vector>
  <CGAL/Exact_predicates_inexact_constructions_kernel.h>
  <CGAL/Surface_mesh.h>
  <CGAL/Polyhedron_3.h>
  <CGAL/Polyhedron_items_with_id_3.h>
  <CGAL/boost/graph/helpers.h>
  <CGAL/boost/graph/iterator.h>
  <CGAL/boost/graph/named_params_helper.h>
  <CGAL/boost/graph/Euler_operations.h>
  <CGAL/Polygon_mesh_processing/compute_normal.h>
  <boost/graph/graph_traits.hpp>
  <boost/property_map/property_map.hpp>
  <Eigen/Sparse>)

string(TOUPPER "${CMAKE_BUILD_TYPE}" _reeb_skeleton_build_type)
set(_reeb_skeleton_optimised FALSE)
if(_reeb_skeleton_build_type STREQUAL "RELEASE" OR _reeb_skeleton_build_type STREQUAL "RELWITHDEBINFO")
  set(_reeb_skeleton_optimised TRUE)
endif()

# reeb_skeleton_check_target(<target> TEST|EXAMPLE): the flags above.  The
# first target of a kind compiles the kind's precompiled header; the others
# reuse it (GCC accepts it only with the same flags: -Winvalid-pch says so).
function(reeb_skeleton_check_target target kind)
  if(_reeb_skeleton_optimised AND REEB_SKELETON_CHECK_OPTIMIZATION)
    target_compile_options(${target} PRIVATE ${REEB_SKELETON_CHECK_OPTIMIZATION})
  endif()
  if(NOT REEB_SKELETON_PRECOMPILED_HEADERS)
    return()
  endif()
  target_compile_options(${target} PRIVATE -Winvalid-pch)
  get_property(holder GLOBAL PROPERTY REEB_SKELETON_PCH_${kind})
  if(holder)
    target_precompile_headers(${target} REUSE_FROM ${holder})
  else()
    set(headers ${REEB_SKELETON_THIRD_PARTY_HEADERS})
    if(kind STREQUAL "TEST")
      list(APPEND headers <catch2/catch.hpp>)
    endif()
    target_precompile_headers(${target} PRIVATE ${headers})
    set_property(GLOBAL PROPERTY REEB_SKELETON_PCH_${kind} ${target})
  endif()
endfunction()
