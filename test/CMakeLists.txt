# Catch2 tests: a TU that includes CGAL's mesh, BGL and heat-method headers
# costs ~40 s of CPU and ~1.5 GB of memory.
find_package(Catch2 2 REQUIRED)

# The test files are grouped into a few programs, and each group is compiled
# as one translation unit (CMake's unity build): every file instantiates the
# same pipeline, distances and mesh types again.  Measured with GCC 12 at -O1:
# test_skeleton, test_constrictions and test_affine_invariant cost 158 s of
# CPU apart and 88 s together.  Each file keeps its own CTest entry (Catch's
# file-name tags, `-#`) and its helpers in a namespace named after it.
# -DREEB_SKELETON_UNITY_TESTS=OFF compiles the files one by one (faster
# rebuilds while editing one of them).
option(REEB_SKELETON_UNITY_TESTS "Compile each group of test files as one translation unit" ON)
# stem -> program, for test/support/mutation_check.py
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_programs.txt "")

function(reeb_skeleton_add_test_group name)
  set(sources)
  foreach(source ${ARGN})
    get_filename_component(path ${source} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    list(APPEND sources ${path})
  endforeach()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE Reeb_skeleton::IO Catch2::Catch2WithMain)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  reeb_skeleton_check_target(${name})
  target_compile_definitions(${name} PRIVATE
    REEB_SKELETON_DATA_DIR="${REEB_SKELETON_DATA_DIR}"
    REEB_SKELETON_SHARED_DIR="${REEB_SKELETON_SHARED_DIR}")
  if(REEB_SKELETON_UNITY_TESTS)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  foreach(path ${sources})
    get_filename_component(stem ${path} NAME_WE)
    file(APPEND ${CMAKE_CURRENT_BINARY_DIR}/test_programs.txt "${stem} ${name}\n")
    # Test cases tagged [shared] read ../shared/data: they run as their own
    # CTest entry, skipped when the collection is absent (run_shared.sh).
    # -w NoTests: an entry whose filter matches no case fails.
    file(READ ${path} text)
    string(FIND "${text}" "[shared]" at)
    if(NOT at EQUAL -1)
      add_test(NAME ${stem} COMMAND ${name} -w NoTests "-#" "[#${stem}]~[shared]")
      add_test(NAME ${stem}_shared COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/support/run_shared.sh
                                           ${REEB_SKELETON_SHARED_DIR} $<TARGET_FILE:${name}> -w NoTests "-#" "[#${stem}][shared]")
      set_tests_properties(${stem}_shared PROPERTIES SKIP_RETURN_CODE 77)
    else()
      add_test(NAME ${stem} COMMAND ${name} -w NoTests "-#" "[#${stem}]")
    endif()
  endforeach()
endfunction()

# One line per program.  test_sweep stands alone: it turns on the sweep
# engine's invariant checks (a macro before its includes), which must not
# reach the other files' copies of the engine.
reeb_skeleton_add_test_group(test_sweep_program test_sweep.cpp)
reeb_skeleton_add_test_group(test_geometry test_filters.cpp test_io.cpp test_procedural_shapes.cpp
                                           test_distances.cpp test_curvature.cpp)
reeb_skeleton_add_test_group(test_pipeline test_skeleton.cpp test_constrictions.cpp test_affine_invariant.cpp
                                           test_quality.cpp)
reeb_skeleton_add_test_group(test_feature_methods test_fs_metric.cpp test_features.cpp)
reeb_skeleton_add_test_group(test_spectral_methods test_spectral.cpp test_kinematic.cpp)
# The Princeton measures are benchmark code (benchmark/segmentation_metrics.h).
reeb_skeleton_add_test_group(test_segmentation_metrics_program ${PROJECT_SOURCE_DIR}/benchmark/test_segmentation_metrics.cpp)
target_include_directories(test_segmentation_metrics_program PRIVATE ${PROJECT_SOURCE_DIR}/benchmark)
if(TARGET reeb_skeleton)
  # Through the program: its options and outputs, the corpus of unusual
  # inputs (issue 9), random surfaces and options through every composition.
  reeb_skeleton_add_test_group(test_program test_cli.cpp test_corpus.cpp test_stress.cpp)
  target_compile_definitions(test_program PRIVATE REEB_SKELETON_CLI="$<TARGET_FILE:reeb_skeleton>")
  target_link_libraries(test_program PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(test_program reeb_skeleton)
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
                 "-DEXPECTED=epsilon_t is ignored when feature_point_policy_t;tailor_radii_t is ignored when feature_point_policy_t;tailor_measure_t is ignored when feature_point_policy_t;distance_policy_t is ignored when vertex_function_map_t;cutoff_frequency_t is ignored when refinement_policy_t"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/check.cmake)
# The Doxygen manual builds without a warning.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  add_test(NAME doxygen_manual COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target doc)
endif()
