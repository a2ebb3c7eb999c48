# the interface between an episode and what runs it: executors, their registry, observers, typed events,
# the human pace model; nothing heavy (no JSON, no MuJoCo)
add_library(workcell_exec event.cpp registry.cpp human_pace.cpp person_in_the_loop.cpp)
add_library(workcell::exec ALIAS workcell_exec)
target_include_directories(workcell_exec PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(workcell_exec PUBLIC workcell::bt workcell::job)
workcell_warnings(workcell_exec)
