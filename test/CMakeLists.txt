# Catch2 tests, grouped into few translation units: a TU that includes CGAL's
# mesh, BGL and heat-method headers costs ~40 s of CPU and ~1.5 GB of memory.
find_package(Catch2 2 REQUIRED)

function(reeb_skeleton_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE Reeb_skeleton::IO Catch2::Catch2WithMain)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  reeb_skeleton_check_target(${name})
  target_compile_definitions(${name} PRIVATE
    REEB_SKELETON_DATA_DIR="${REEB_SKELETON_DATA_DIR}"
    REEB_SKELETON_SHARED_DIR="${REEB_SKELETON_SHARED_DIR}")
  # Test cases tagged [shared] read ../shared/data: they run as their own
  # CTest entry, skipped when the collection is absent (run_shared.sh).
  set(uses_shared FALSE)
  foreach(source ${ARGN})
    get_filename_component(path ${source} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    file(READ ${path} text)
    string(FIND "${text}" "[shared]" at)
    if(NOT at EQUAL -1)
      set(uses_shared TRUE)
    endif()
  endforeach()
  if(uses_shared)
    add_test(NAME ${name} COMMAND ${name} "~[shared]")
    add_test(NAME ${name}_shared COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/support/run_shared.sh
                                         ${REEB_SKELETON_SHARED_DIR} $<TARGET_FILE:${name}>)
    set_tests_properties(${name}_shared PROPERTIES SKIP_RETURN_CODE 77)
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
endfunction()

# One line per translation unit.
reeb_skeleton_add_test(test_sweep test_sweep.cpp)
reeb_skeleton_add_test(test_filters test_filters.cpp)
reeb_skeleton_add_test(test_io test_io.cpp)
reeb_skeleton_add_test(test_procedural_shapes test_procedural_shapes.cpp)
reeb_skeleton_add_test(test_distances test_distances.cpp)
reeb_skeleton_add_test(test_curvature test_curvature.cpp)
reeb_skeleton_add_test(test_skeleton test_skeleton.cpp)
reeb_skeleton_add_test(test_constrictions test_constrictions.cpp)
reeb_skeleton_add_test(test_affine_invariant test_affine_invariant.cpp)
reeb_skeleton_add_test(test_fs_metric test_fs_metric.cpp)
reeb_skeleton_add_test(test_features test_features.cpp)
# The Princeton measures are benchmark code (benchmark/segmentation_metrics.h).
reeb_skeleton_add_test(test_segmentation_metrics ${PROJECT_SOURCE_DIR}/benchmark/test_segmentation_metrics.cpp)
target_include_directories(test_segmentation_metrics PRIVATE ${PROJECT_SOURCE_DIR}/benchmark)
reeb_skeleton_add_test(test_spectral test_spectral.cpp)
reeb_skeleton_add_test(test_kinematic test_kinematic.cpp)
if(TARGET reeb_skeleton)
  reeb_skeleton_add_test(test_cli test_cli.cpp)
  target_compile_definitions(test_cli PRIVATE REEB_SKELETON_CLI="$<TARGET_FILE:reeb_skeleton>")
  target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(test_cli reeb_skeleton)
  # The corpus of unusual inputs and option values (issue 9), through the program.
  reeb_skeleton_add_test(test_corpus test_corpus.cpp)
  target_compile_definitions(test_corpus PRIVATE REEB_SKELETON_CLI="$<TARGET_FILE:reeb_skeleton>")
  target_link_libraries(test_corpus PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(test_corpus reeb_skeleton)
  # Random surfaces, functions and options through every composition of the program.
  reeb_skeleton_add_test(test_stress test_stress.cpp)
  target_compile_definitions(test_stress PRIVATE REEB_SKELETON_CLI="$<TARGET_FILE:reeb_skeleton>")
  target_link_libraries(test_stress PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(test_stress reeb_skeleton)
endif()
# find_package(Reeb_skeleton) from an install prefix.
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run.cmake)
# Named parameters a method would ignore are compile errors: the case file is
# built on its own (not by `all`, syntax only) and must fail with the
# package's message for each of its cases.
add_executable(compile_fail_ignored EXCLUDE_FROM_ALL compile_fail/ignored_parameters.cpp)
target_link_libraries(compile_fail_ignored PRIVATE Reeb_skeleton::Reeb_skeleton)
target_compile_options(compile_fail_ignored PRIVATE -fsyntax-only)
add_test(NAME compile_fail_ignored
         COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PROJECT_BINARY_DIR} -DTARGET=compile_fail_ignored
                 "-DEXPECTED=epsilon_t is ignored when feature_point_policy_t;tailor_radii_t is ignored when feature_point_policy_t;distance_policy_t is ignored when vertex_function_map_t;cutoff_frequency_t is ignored when refinement_policy_t"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/check.cmake)
# The Doxygen manual builds without a warning.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  add_test(NAME doxygen_manual COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target doc)
endif()
