add_executable(workcell_alloc_tests
  problem_test.cpp
  solver_test.cpp
  solver_families_test.cpp
  availability_policy_test.cpp
  makespan_test.cpp)
# the canonical tests reach the internal header of the library
target_include_directories(workcell_alloc_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/alloc)
target_link_libraries(workcell_alloc_tests PRIVATE workcell::alloc GTest::gtest GTest::gmock GTest::gtest_main)
workcell_warnings(workcell_alloc_tests)
gtest_discover_tests(workcell_alloc_tests)
