# the page and the HTTP API of `workcell serve` (cpp-httplib, from libcpp-httplib-dev)
set(assets ${CMAKE_CURRENT_SOURCE_DIR}/assets/index.html ${CMAKE_CURRENT_SOURCE_DIR}/assets/app.js
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/style.css)
# the list goes to the script joined by '|', since a ';' in a command's argument would split it
string(REPLACE ";" "|" asset_list "${assets}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/assets.hpp
  COMMAND ${CMAKE_COMMAND} "-DASSETS=${asset_list}" -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/assets.hpp
    -P ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  DEPENDS ${assets} ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  COMMENT "embedding the page of workcell serve"
  VERBATIM)
add_library(workcell_serve live_board.cpp live_executor.cpp server.cpp ${CMAKE_CURRENT_BINARY_DIR}/assets.hpp)
add_library(workcell::serve ALIAS workcell_serve)
target_include_directories(workcell_serve PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(workcell_serve PUBLIC workcell::episode workcell::report
  PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json Threads::Threads)
target_compile_features(workcell_serve PUBLIC cxx_std_20)
workcell_warnings(workcell_serve)
