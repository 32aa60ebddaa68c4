# Fails when Doxygen wrote a warning: the manual is kept at zero warnings.
file(READ ${LOG} log)
string(STRIP "${log}" log)
if(NOT log STREQUAL "")
  message(FATAL_ERROR "Doxygen warnings (${LOG}):\n${log}")
endif()
message(STATUS "Doxygen: no warning")
