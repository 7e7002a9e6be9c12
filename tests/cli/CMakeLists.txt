# End-to-end tests of telltale-cli: they run the built executable.
telltale_add_gtest(test_cli
  SOURCES cli_test.cpp cli_input_test.cpp
  LIBS telltale::io
  LABELS solver)
target_compile_definitions(test_cli PRIVATE TELLTALE_CLI="$<TARGET_FILE:telltale-cli>")
add_dependencies(test_cli telltale-cli)
