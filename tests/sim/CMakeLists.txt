include(${CMAKE_CURRENT_SOURCE_DIR}/scene_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/human_tests.cmake)
add_executable(workcell_sim_tests arm_test.cpp arm_chain_test.cpp arm_reach_test.cpp own_robots_test.cpp physics_episode_test.cpp
  physics_parallel_test.cpp physics_planning_test.cpp contacts_test.cpp)
target_link_libraries(workcell_sim_tests PRIVATE workcell::sim workcell::report nlohmann_json::nlohmann_json GTest::gtest_main GTest::gmock)
target_compile_definitions(workcell_sim_tests PRIVATE WORKCELL_JOBS_DIR="${PROJECT_SOURCE_DIR}/jobs"
  WORKCELL_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/tests/fixtures" WORKCELL_MODELS_DIR_FOR_OWN_ROBOTS="${PROJECT_SOURCE_DIR}/models")
workcell_warnings(workcell_sim_tests)
gtest_discover_tests(workcell_sim_tests DISCOVERY_TIMEOUT 60)
