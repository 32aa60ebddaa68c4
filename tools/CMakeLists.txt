# The command-line program: both mesh types are instantiated in one TU.
# CLI11 parses the command line, nlohmann-json writes the JSON.
add_executable(reeb_skeleton reeb_skeleton.cpp)
target_link_libraries(reeb_skeleton PRIVATE Reeb_skeleton::IO CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS reeb_skeleton RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
