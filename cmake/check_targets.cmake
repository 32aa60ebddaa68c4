# How the tests and the examples are compiled: they are most of the build
# (about 30 CGAL translation units) and run for seconds, so they are built
# for compile time, not for speed.  The program and the benchmarks keep the
# build type's flags (-O3 in Release): their speed is what users measure.
#
# REEB_SKELETON_CHECK_OPTIMIZATION: the optimisation flag of the tests and
# examples in optimised builds (default -O1: a quarter less compile time
# than -O3, 20 s instead of 27 s for an example; the suite still runs in
# seconds).  Empty keeps the build type's.
#
# Precompiled headers were tried and measured a loss: the .gch of CGAL's
# kernel, Surface_mesh, Polyhedron_3, the BGL layer and Eigen is ~500 MB, and
# loading it costs more than parsing the headers (an example: 29.3 s with it,
# 27.1 s without; 30 s more to make each one).

set(REEB_SKELETON_CHECK_OPTIMIZATION "-O1" CACHE STRING
    "Optimisation flag of the tests and examples in Release/RelWithDebInfo builds (empty: the build type's)")

string(TOUPPER "${CMAKE_BUILD_TYPE}" _reeb_skeleton_build_type)
set(_reeb_skeleton_optimised FALSE)
if(_reeb_skeleton_build_type STREQUAL "RELEASE" OR _reeb_skeleton_build_type STREQUAL "RELWITHDEBINFO")
  set(_reeb_skeleton_optimised TRUE)
endif()

# reeb_skeleton_check_target(<target>): the flags above (after the build
# type's: the last -O wins).
function(reeb_skeleton_check_target target)
  if(_reeb_skeleton_optimised AND REEB_SKELETON_CHECK_OPTIMIZATION)
    target_compile_options(${target} PRIVATE ${REEB_SKELETON_CHECK_OPTIMIZATION})
  endif()
endfunction()
