add_executable(workcell_report_tests
  event_json_test.cpp
  chart_test.cpp
  gantt_test.cpp
  plot_test.cpp
  output_folder_test.cpp
  statistics_test.cpp
  sweep_report_test.cpp
  sweep_folder_test.cpp
  run_report_test.cpp
  text_channel_test.cpp
)
# tinyxml2 parses the generated SVG back; the library itself does not need it
target_link_libraries(workcell_report_tests PRIVATE workcell::report tinyxml2::tinyxml2 nlohmann_json::nlohmann_json GTest::gtest_main GTest::gmock)
target_compile_definitions(workcell_report_tests PRIVATE WORKCELL_JOBS_DIR="${PROJECT_SOURCE_DIR}/jobs")
workcell_warnings(workcell_report_tests)
gtest_discover_tests(workcell_report_tests)
