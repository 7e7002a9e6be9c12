telltale_add_gtest(test_core SOURCES validation_test.cpp LIBS telltale::core LABELS solver)
