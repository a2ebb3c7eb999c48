# Benchmarks, one folder per area they measure (bench/<area>/); each prints a ratio against its baseline.
# one allocation solve: every cost family at 4x1 ... 1000x1000, our fast path against a textbook
# reference written for the benchmark (lsap_reference.cpp, not part of the library) and against glpk
add_executable(workcell_alloc_bench alloc/alloc_solve_bench.cpp alloc/lsap_reference.cpp)
target_link_libraries(workcell_alloc_bench PRIVATE workcell::alloc benchmark::benchmark)
workcell_warnings(workcell_alloc_bench)

# times our fast path on instances written by lsap_vs_scipy.py, so SciPy is measured on the same matrices
add_executable(workcell_lsap_timer alloc/lsap_timer.cpp alloc/lsap_reference.cpp)
target_link_libraries(workcell_lsap_timer PRIVATE workcell::alloc)
workcell_warnings(workcell_lsap_timer)

add_executable(workcell_bt_bench bt/bt_tick_bench.cpp)
target_link_libraries(workcell_bt_bench PRIVATE workcell::bt benchmark::benchmark)
workcell_warnings(workcell_bt_bench)

if(TARGET workcell::sim)
  # inverse kinematics per solve for the 6-DoF and 7-DoF chains
  add_executable(workcell_ik_bench robot/ik_bench.cpp)
  target_link_libraries(workcell_ik_bench PRIVATE workcell::sim benchmark::benchmark)
  target_compile_definitions(workcell_ik_bench PRIVATE WORKCELL_MODELS_DIR_FOR_BENCH="${PROJECT_SOURCE_DIR}/models")
  workcell_warnings(workcell_ik_bench)

  # the joint-space planner (OMPL) per query: median and worst
  add_executable(workcell_joint_planner_bench robot/joint_planner_bench.cpp)
  target_link_libraries(workcell_joint_planner_bench PRIVATE workcell::sim benchmark::benchmark)
  target_compile_definitions(workcell_joint_planner_bench PRIVATE WORKCELL_MODELS_DIR_FOR_BENCH="${PROJECT_SOURCE_DIR}/models")
  workcell_warnings(workcell_joint_planner_bench)

  # planning every (task, arm) estimate of a job whose ten arms may all do every task
  add_executable(workcell_plan_bench sim/plan_bench.cpp)
  target_link_libraries(workcell_plan_bench PRIVATE workcell::sim workcell::episode benchmark::benchmark)
  target_compile_definitions(workcell_plan_bench PRIVATE WORKCELL_SOURCE_DIR_FOR_BENCH="${PROJECT_SOURCE_DIR}")
  workcell_warnings(workcell_plan_bench)
endif()

if(TARGET workcell::render)
  # frames per second of the offscreen renderer against a bare OSMesa + mjr_render loop
  add_executable(workcell_render_bench render/render_bench.cpp)
  # the bare-loop baseline drives OSMesa and mjr_* directly
  target_link_libraries(workcell_render_bench PRIVATE workcell::render workcell::sim workcell_osmesa benchmark::benchmark)
  workcell_warnings(workcell_render_bench)
endif()
