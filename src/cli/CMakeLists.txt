add_executable(workcell main.cpp tree_commands.cpp episode_commands.cpp bench_commands.cpp node_registry.cpp)
target_link_libraries(workcell PRIVATE workcell::bt workcell::episode CLI11::CLI11)
workcell_warnings(workcell)
set_target_properties(workcell PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
