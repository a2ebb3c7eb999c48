add_executable(workcell_serve_tests serve_test.cpp)
target_link_libraries(workcell_serve_tests PRIVATE workcell::serve PkgConfig::HTTPLIB nlohmann_json::nlohmann_json
  GTest::gtest_main GTest::gmock)
target_compile_definitions(workcell_serve_tests PRIVATE WORKCELL_JOBS_DIR="${PROJECT_SOURCE_DIR}/jobs")
workcell_warnings(workcell_serve_tests)
gtest_discover_tests(workcell_serve_tests DISCOVERY_TIMEOUT 60)
# a person finishes the paper job from the page, in headless Chromium; scripts/test.sh installs it, and
# without it the test fails and says so rather than being left out
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME Serve.BrowserFinishesPaperJob
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py $<TARGET_FILE:workcell>
            chromium ${PROJECT_SOURCE_DIR}/jobs/paper-table2 w4 ${CMAKE_CURRENT_BINARY_DIR}/serve-page.png)
  set_tests_properties(Serve.BrowserFinishesPaperJob PROPERTIES TIMEOUT 300)
endif()
