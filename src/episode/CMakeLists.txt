add_library(workcell_episode
  allocation.cpp episode_context.cpp nominal_executor.cpp
  role_allocator.cpp agent_handler.cpp task_action.cpp nodes.cpp episode.cpp alloc_benchmark.cpp
  worker_board.cpp run.cpp optimum.cpp sweep.cpp sweep_plan.cpp timeline.cpp)
add_library(workcell::episode ALIAS workcell_episode)
target_include_directories(workcell_episode PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
# workcell/version.hpp, generated: a sweep's identity names the version that computed it
target_include_directories(workcell_episode PRIVATE ${PROJECT_BINARY_DIR}/include)
target_link_libraries(workcell_episode
  PUBLIC workcell::bt workcell::alloc workcell::job workcell::exec
  PRIVATE tinyxml2::tinyxml2)
workcell_warnings(workcell_episode)
