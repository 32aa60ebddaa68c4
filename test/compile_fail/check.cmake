# Builds TARGET in BINARY_DIR, expects the build to fail, and expects every
# message of the list EXPECTED in the compiler's output.
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY_DIR} --target ${TARGET}
                RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(result EQUAL 0)
  message(FATAL_ERROR "${TARGET} compiled: the ignored parameters were accepted")
endif()
foreach(expected IN LISTS EXPECTED)
  string(FIND "${out}${err}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${TARGET}: no \"${expected}\" in the compiler's output:\n${out}${err}")
  endif()
  message(STATUS "found: ${expected}")
endforeach()
