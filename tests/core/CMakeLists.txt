telltale_add_gtest(test_core SOURCES validation_test.cpp LIBS telltale::core LABELS solver)
# The include boundaries (scripts/check_includes.sh): no detail/ header used outside its library.
add_test(NAME IncludeBoundaries.DetailHeadersStayInTheirLibrary
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_includes.sh)
set_tests_properties(IncludeBoundaries.DetailHeadersStayInTheirLibrary PROPERTIES LABELS solver)
