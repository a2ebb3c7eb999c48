add_executable(workcell_alloc_bench alloc_solve_bench.cpp)
target_link_libraries(workcell_alloc_bench PRIVATE workcell::alloc benchmark::benchmark)
workcell_warnings(workcell_alloc_bench)

add_executable(workcell_bt_bench bt_tick_bench.cpp)
target_link_libraries(workcell_bt_bench PRIVATE workcell::bt benchmark::benchmark)
workcell_warnings(workcell_bt_bench)
