add_executable(workcell_alloc_bench alloc_solve_bench.cpp)
target_link_libraries(workcell_alloc_bench PRIVATE workcell::alloc benchmark::benchmark)
workcell_warnings(workcell_alloc_bench)

add_executable(workcell_bt_bench bt_tick_bench.cpp)
target_link_libraries(workcell_bt_bench PRIVATE workcell::bt benchmark::benchmark)
workcell_warnings(workcell_bt_bench)

if(TARGET workcell::sim)
  # inverse kinematics per solve for the 6-DoF and 7-DoF chains
  add_executable(workcell_ik_bench ik_bench.cpp)
  target_link_libraries(workcell_ik_bench PRIVATE workcell::sim benchmark::benchmark)
  target_compile_definitions(workcell_ik_bench PRIVATE WORKCELL_MODELS_DIR_FOR_BENCH="${PROJECT_SOURCE_DIR}/models")
  workcell_warnings(workcell_ik_bench)
endif()
