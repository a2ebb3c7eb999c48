# the offscreen renderer, the frame recorder and the contact sheet; the tests read PNGs back with libpng
find_package(PNG REQUIRED)
add_executable(workcell_render_tests render_test.cpp)
target_link_libraries(workcell_render_tests PRIVATE workcell::render workcell::sim workcell::episode PNG::PNG GTest::gtest_main)
workcell_warnings(workcell_render_tests)
gtest_discover_tests(workcell_render_tests DISCOVERY_TIMEOUT 60)

# workcell run --render and its options, through the binary
add_executable(workcell_render_cli_tests render_cli_test.cpp)
target_link_libraries(workcell_render_cli_tests PRIVATE GTest::gtest_main GTest::gmock)
target_compile_definitions(workcell_render_cli_tests PRIVATE
  WORKCELL_BIN="$<TARGET_FILE:workcell>" WORKCELL_JOBS_DIR="${PROJECT_SOURCE_DIR}/jobs")
add_dependencies(workcell_render_cli_tests workcell)
workcell_warnings(workcell_render_cli_tests)
gtest_discover_tests(workcell_render_cli_tests DISCOVERY_TIMEOUT 60)
