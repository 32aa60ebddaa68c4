# Benchmarks: variant comparisons and peers, machine-readable output.
# Each program prints the flags it was built with (CMake's Release is -O3).

string(TOUPPER "${CMAKE_BUILD_TYPE}" REEB_SKELETON_BUILD_TYPE_UPPER)
get_target_property(REEB_SKELETON_CGAL_OPTIONS CGAL::CGAL INTERFACE_COMPILE_OPTIONS)
if(NOT REEB_SKELETON_CGAL_OPTIONS)
  set(REEB_SKELETON_CGAL_OPTIONS "")
endif()
# CGAL wraps its options in $<$<COMPILE_LANGUAGE:CXX>:...>; keep the option only.
string(REGEX REPLACE "\\$<\\$<COMPILE_LANGUAGE:CXX>:([^>]*)>" "\\1"
       REEB_SKELETON_CGAL_OPTIONS "${REEB_SKELETON_CGAL_OPTIONS}")
string(REPLACE ";" " " REEB_SKELETON_CGAL_OPTIONS "${REEB_SKELETON_CGAL_OPTIONS}")
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${REEB_SKELETON_BUILD_TYPE_UPPER}} -std=c++${CMAKE_CXX_STANDARD} ${REEB_SKELETON_CGAL_OPTIONS}"
       REEB_SKELETON_BENCHMARK_FLAGS)

# Not built by `all` (the normal build and test run): `cmake --build build
# --target benchmarks` builds them all, as CI does, so that none can rot.
add_custom_target(benchmarks)
function(reeb_skeleton_add_benchmark name)
  add_executable(${name} EXCLUDE_FROM_ALL ${ARGN})
  add_dependencies(benchmarks ${name})
  target_link_libraries(${name} PRIVATE Reeb_skeleton::IO)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/test/support)
  target_compile_definitions(${name} PRIVATE
    REEB_SKELETON_SHARED_DIR="${REEB_SKELETON_SHARED_DIR}"
    REEB_SKELETON_DATA_DIR="${REEB_SKELETON_DATA_DIR}"
    REEB_SKELETON_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
    REEB_SKELETON_CXX_FLAGS="${REEB_SKELETON_BENCHMARK_FLAGS}"
    REEB_SKELETON_CXX_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
endfunction()

# Time per stage of the main method against a Dijkstra baseline.
reeb_skeleton_add_benchmark(pipeline_benchmark pipeline_benchmark.cpp)
# Princeton segmentation benchmark: our part map vs CGAL's SDF segmentation.
reeb_skeleton_add_benchmark(segmentation_benchmark segmentation_benchmark.cpp)
# Accuracy and cost of the distance policies.
reeb_skeleton_add_benchmark(bench_distance_policies bench_distance_policies.cpp)
# Curvature policies: costs, and the evidence behind the Tailor threshold.
reeb_skeleton_add_benchmark(curvature_benchmark curvature_benchmark.cpp)
# Tables 1 and 2 of the paper: constrictions per cutoff, time per stage.
reeb_skeleton_add_benchmark(constriction_table constriction_table.cpp)
# Every composition of feature points x distance x graph builder, with the
# stability of the counts under a rigid motion (JSON lines and two tables).
reeb_skeleton_add_benchmark(variant_benchmark variant_benchmark.cpp)
# Reading: our reader against CGAL's, and the shapes that once made it quadratic.
reeb_skeleton_add_benchmark(read_benchmark read_benchmark.cpp)
# Feature classification (paper 003) with CGAL's jet fitting and isotropic remeshing as peers.
reeb_skeleton_add_benchmark(feature_benchmark feature_benchmark.cpp)
# Blends against creases (issue 12): filleted solids of revolution, both response rules.
reeb_skeleton_add_benchmark(fillet_benchmark fillet_benchmark.cpp)
# Kinematic Reeb graph on the shared mesh sequences (the paper's Table 1),
# against bare Spectra shift-invert solves of the same matrices.
reeb_skeleton_add_benchmark(kinematic_benchmark kinematic_benchmark.cpp)
# Robustness of mu to noise (several draws), a hole and a cut-off limb, by
# extrema rule, on the cat and on procedural shapes with known tips.
reeb_skeleton_add_benchmark(kinematic_robustness_benchmark kinematic_robustness_benchmark.cpp)
# Feature points, constrictions, parts and ring leaves against the ground
# truth of procedural articulated shapes (clean, moved, noisy, re-meshed).
reeb_skeleton_add_benchmark(shape_quality_benchmark shape_quality_benchmark.cpp)
# What the input and answer checks cost against the pipeline they guard.
reeb_skeleton_add_benchmark(input_checks_benchmark input_checks_benchmark.cpp)
