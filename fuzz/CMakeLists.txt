# libFuzzer targets (clang's -fsanitize=fuzzer); built by scripts/sanitize.sh
# in build-asan/ together with the sanitizers, run by scripts/fuzz.sh.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "REEB_SKELETON_BUILD_FUZZERS needs clang (libFuzzer)")
endif()
add_executable(fuzz_read_mesh fuzz_read_mesh.cpp)
target_link_libraries(fuzz_read_mesh PRIVATE Reeb_skeleton::IO)
target_compile_options(fuzz_read_mesh PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_read_mesh PRIVATE -fsanitize=fuzzer)
