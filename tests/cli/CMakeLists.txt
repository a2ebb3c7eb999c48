add_executable(workcell_cli_tests cli_test.cpp robustness_test.cpp)
target_link_libraries(workcell_cli_tests PRIVATE nlohmann_json::nlohmann_json tinyxml2::tinyxml2
  GTest::gtest_main GTest::gmock)
target_compile_definitions(workcell_cli_tests PRIVATE
  WORKCELL_BIN="$<TARGET_FILE:workcell>" WORKCELL_JOBS_DIR="${PROJECT_SOURCE_DIR}/jobs")
add_dependencies(workcell_cli_tests workcell)
workcell_warnings(workcell_cli_tests)
gtest_discover_tests(workcell_cli_tests DISCOVERY_TIMEOUT 60)
if(WORKCELL_WITH_SIM)
  target_compile_definitions(workcell_cli_tests PRIVATE WORKCELL_HAS_SIM)
endif()
