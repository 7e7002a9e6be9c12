telltale_add_gtest(test_wind SOURCES wind_test.cpp LIBS telltale::wind LABELS solver)
