find_package(CLI11 REQUIRED)
add_executable(telltale-cli main.cpp)
target_link_libraries(telltale-cli PRIVATE telltale::solver CLI11::CLI11)
install(TARGETS telltale-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
