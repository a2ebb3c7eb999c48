# tests of the person (human proxy) that need no scene; the proxy in a scene is tested in tests/sim
add_executable(workcell_human_unit_tests walk_planner_test.cpp)
target_link_libraries(workcell_human_unit_tests PRIVATE workcell::human GTest::gtest_main)
workcell_warnings(workcell_human_unit_tests)
gtest_discover_tests(workcell_human_unit_tests DISCOVERY_TIMEOUT 60)
