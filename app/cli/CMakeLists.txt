find_package(CLI11 REQUIRED)
add_executable(telltale-cli main.cpp run_command.cpp progress.cpp verify_command.cpp vpp_command.cpp sweep_command.cpp import_command.cpp)
target_link_libraries(telltale-cli PRIVATE telltale::solver CLI11::CLI11)
# The examples folder for `verify`, a definition of verify_command.cpp alone: a -D with an
# absolute path is in the unit's ccache key, so a clone elsewhere recompiles that unit only.
set_property(SOURCE verify_command.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             TELLTALE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples")
install(TARGETS telltale-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
