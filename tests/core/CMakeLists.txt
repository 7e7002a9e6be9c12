telltale_add_gtest(test_core SOURCES validation_test.cpp LIBS telltale::core LABELS solver)
# Its own program: the wait policy is set before libgomp starts (core/thread_policy.h), and
# the environment says otherwise.
telltale_add_gtest(test_core_thread_policy SOURCES thread_policy_test.cpp LIBS telltale::core LABELS solver
  PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=ACTIVE")
# The include boundaries (scripts/check_includes.sh): no detail/ header used outside its library.
add_test(NAME IncludeBoundaries.DetailHeadersStayInTheirLibrary
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_includes.sh)
set_tests_properties(IncludeBoundaries.DetailHeadersStayInTheirLibrary PROPERTIES LABELS solver)
# And with no OMP_WAIT_POLICY at all (the program then starts itself again with it added).
add_test(NAME ThreadPolicy.PassiveWithoutTheVariable COMMAND test_core_thread_policy)
set_tests_properties(ThreadPolicy.PassiveWithoutTheVariable PROPERTIES LABELS solver
  ENVIRONMENT_MODIFICATION "OMP_WAIT_POLICY=unset:")
