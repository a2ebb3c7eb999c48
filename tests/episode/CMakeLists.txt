add_executable(workcell_episode_tests pah_test.cpp episode_test.cpp variability_test.cpp
  optimum_test.cpp sweep_test.cpp sweep_plan_test.cpp allocation_order_test.cpp bookkeeping_test.cpp timeline_test.cpp)
target_link_libraries(workcell_episode_tests PRIVATE workcell::episode workcell::report nlohmann_json::nlohmann_json GTest::gtest_main GTest::gmock)
target_compile_definitions(workcell_episode_tests PRIVATE WORKCELL_JOBS_DIR="${PROJECT_SOURCE_DIR}/jobs")
workcell_warnings(workcell_episode_tests)
gtest_discover_tests(workcell_episode_tests DISCOVERY_TIMEOUT 60)
