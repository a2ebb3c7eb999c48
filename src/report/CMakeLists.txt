# charts written as standalone SVG text; no third-party dependencies
add_library(workcell_report
  gantt.cpp
  plot.cpp
)
add_library(workcell::report ALIAS workcell_report)
target_include_directories(workcell_report PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_features(workcell_report PUBLIC cxx_std_20)
workcell_warnings(workcell_report)
