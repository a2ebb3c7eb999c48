# writers of results: summary.json, events.jsonl, CSV tables, SVG charts, and output folders written all
# or nothing
add_library(workcell_report
  event_json.cpp
  chart.cpp
  gantt.cpp
  json_writer.cpp
  plot.cpp
  output_folder.cpp
  run_report.cpp
  statistics.cpp
  sweep_charts.cpp
  sweep_folder.cpp
  text_channel.cpp
  sweep_json.cpp
  sweep_statistics.cpp
  sweep_tables.cpp
)
add_library(workcell::report ALIAS workcell_report)
target_include_directories(workcell_report PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(workcell_report PUBLIC workcell::episode workcell::exec PRIVATE nlohmann_json::nlohmann_json)
target_compile_features(workcell_report PUBLIC cxx_std_20)
workcell_warnings(workcell_report)
