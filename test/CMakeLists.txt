# Catch2 tests, grouped into few translation units: a TU that includes CGAL's
# mesh, BGL and heat-method headers costs ~40 s of CPU and ~1.5 GB of memory.
find_package(Catch2 2 REQUIRED)

function(reeb_skeleton_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE Reeb_skeleton::Reeb_skeleton Catch2::Catch2WithMain)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE
    REEB_SKELETON_DATA_DIR="${REEB_SKELETON_DATA_DIR}"
    REEB_SKELETON_SHARED_DIR="${REEB_SKELETON_SHARED_DIR}")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

# One line per translation unit.
reeb_skeleton_add_test(test_sweep test_sweep.cpp)
reeb_skeleton_add_test(test_io test_io.cpp)
reeb_skeleton_add_test(test_segmentation_metrics test_segmentation_metrics.cpp)
reeb_skeleton_add_test(test_procedural_shapes test_procedural_shapes.cpp)
reeb_skeleton_add_test(test_distances test_distances.cpp)
reeb_skeleton_add_test(test_curvature test_curvature.cpp)
reeb_skeleton_add_test(test_skeleton test_skeleton.cpp)
reeb_skeleton_add_test(test_constrictions test_constrictions.cpp)
reeb_skeleton_add_test(test_affine_invariant test_affine_invariant.cpp)
reeb_skeleton_add_test(test_spectral test_spectral.cpp)
if(TARGET reeb_skeleton)
  reeb_skeleton_add_test(test_cli test_cli.cpp)
  target_compile_definitions(test_cli PRIVATE REEB_SKELETON_CLI="$<TARGET_FILE:reeb_skeleton>")
  add_dependencies(test_cli reeb_skeleton)
endif()
# find_package(Reeb_skeleton) from an install prefix.
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run.cmake)
