# End-to-end tests of telltale-cli: they run the built executable.
telltale_add_gtest(test_cli
  SOURCES cli_test.cpp cli_input_test.cpp import_sailcut_test.cpp cli_vpp_slurm_test.cpp cli_touching_sails_test.cpp
  LIBS telltale::io
  LABELS solver)
target_compile_definitions(test_cli PRIVATE TELLTALE_CLI="$<TARGET_FILE:telltale-cli>")
add_dependencies(test_cli telltale-cli)

# Signals inside a long step (a 150 x 150 structures grid): heavy.
telltale_add_gtest(test_cli_signals
  SOURCES cli_signal_test.cpp
  LIBS telltale::io
  LABELS solver heavy)
target_compile_definitions(test_cli_signals PRIVATE TELLTALE_CLI="$<TARGET_FILE:telltale-cli>")
add_dependencies(test_cli_signals telltale-cli)

# The VPP's best-trim table through the sweep's process pool against the serial path:
# minutes of coupled runs (heavy).
telltale_add_gtest(test_cli_vpp_cases
  SOURCES cli_vpp_cases_test.cpp
  LIBS telltale::io
  LABELS heavy)
target_compile_definitions(test_cli_vpp_cases PRIVATE TELLTALE_CLI="$<TARGET_FILE:telltale-cli>")
add_dependencies(test_cli_vpp_cases telltale-cli)
