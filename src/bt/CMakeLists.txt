add_library(workcell_bt
  status.cpp convert.cpp ports.cpp blackboard.cpp tree_node.cpp tree.cpp
  tree_document.cpp factory.cpp xml_writer.cpp loggers.cpp names.cpp script.cpp
  controls/sequence_node.cpp controls/sequence_with_memory_node.cpp controls/reactive_sequence_node.cpp
  controls/fallback_node.cpp controls/reactive_fallback_node.cpp controls/parallel_node.cpp
  controls/if_then_else_node.cpp controls/parallel_all_node.cpp controls/while_do_else_node.cpp
  controls/try_catch_node.cpp controls/ordered_control_node.cpp controls/reactive_control_node.cpp
  decorators/inverter_node.cpp decorators/force_success_node.cpp decorators/force_failure_node.cpp
  decorators/retry_node.cpp decorators/repeat_node.cpp decorators/timeout_node.cpp decorators/delay_node.cpp
  decorators/keep_running_until_failure_node.cpp decorators/subtree_node.cpp decorators/entry_updated_node.cpp
  decorators/result_mapping_node.cpp decorators/counting_decorator_node.cpp
  actions/set_blackboard_node.cpp actions/sleep_node.cpp actions/script_node.cpp)
add_library(workcell::bt ALIAS workcell_bt)
target_include_directories(workcell_bt PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(workcell_bt PRIVATE tinyxml2::tinyxml2 pugixml::pugixml)
target_compile_features(workcell_bt PUBLIC cxx_std_20)
workcell_warnings(workcell_bt)
