add_executable(workcell_cli_tests cli_test.cpp robustness_test.cpp)
target_link_libraries(workcell_cli_tests PRIVATE nlohmann_json::nlohmann_json tinyxml2::tinyxml2
  GTest::gtest_main GTest::gmock)
target_compile_definitions(workcell_cli_tests PRIVATE
  WORKCELL_BIN="$<TARGET_FILE:workcell>" WORKCELL_JOBS_DIR="${PROJECT_SOURCE_DIR}/jobs"
  WORKCELL_ROOT_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(workcell_cli_tests workcell)
workcell_warnings(workcell_cli_tests)
gtest_discover_tests(workcell_cli_tests DISCOVERY_TIMEOUT 60)
if(WORKCELL_WITH_SIM)
  target_compile_definitions(workcell_cli_tests PRIVATE WORKCELL_HAS_SIM)
endif()
if(TARGET workcell_serve)
  target_compile_definitions(workcell_cli_tests PRIVATE WORKCELL_HAS_SERVE)
endif()
# one sweep, the same files: threads, shards + merge, and two MPI ranks when workcell is built with MPI
set(_mpiexec "")
if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  set(_mpiexec "${MPIEXEC_EXECUTABLE}")
endif()
add_test(NAME SweepIdentity.ThreadsShardsAndMpi
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_identity.sh $<TARGET_FILE:workcell>
          ${PROJECT_SOURCE_DIR}/jobs/paper-table2-stochastic ${_mpiexec})
