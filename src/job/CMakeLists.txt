add_library(workcell_job job.cpp robot_rules.cpp steps.cpp yaml_reader.cpp)
add_library(workcell::job ALIAS workcell_job)
target_include_directories(workcell_job PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(workcell_job PRIVATE yaml-cpp)
target_compile_features(workcell_job PUBLIC cxx_std_20)
workcell_warnings(workcell_job)
