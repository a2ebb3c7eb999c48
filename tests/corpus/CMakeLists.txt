# the malformed-input corpus (helper E): one GoogleTest test per folder of cases/, see README.md
add_executable(workcell_corpus_tests corpus_test.cpp)
target_link_libraries(workcell_corpus_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main GTest::gmock)
target_compile_definitions(workcell_corpus_tests PRIVATE
  WORKCELL_BIN="$<TARGET_FILE:workcell>"
  WORKCELL_JOBS_DIR="${PROJECT_SOURCE_DIR}/jobs"
  WORKCELL_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/cases")
add_dependencies(workcell_corpus_tests workcell)
if(WORKCELL_WITH_SIM)
  target_compile_definitions(workcell_corpus_tests PRIVATE WORKCELL_HAS_SIM)
endif()
workcell_warnings(workcell_corpus_tests)
# PRE_TEST: the cases are listed when ctest runs, so a new case folder needs no rebuild
gtest_discover_tests(workcell_corpus_tests DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST)
