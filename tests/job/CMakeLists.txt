add_executable(workcell_job_tests job_test.cpp)
target_link_libraries(workcell_job_tests PRIVATE workcell::job GTest::gtest_main GTest::gmock)
workcell_warnings(workcell_job_tests)
gtest_discover_tests(workcell_job_tests DISCOVERY_TIMEOUT 60)
