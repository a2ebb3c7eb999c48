add_executable(workcell_exec_tests exec_test.cpp)
target_link_libraries(workcell_exec_tests PRIVATE workcell::exec GTest::gtest_main GTest::gmock)
workcell_warnings(workcell_exec_tests)
gtest_discover_tests(workcell_exec_tests)
