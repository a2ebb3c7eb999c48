# offscreen rendering of the MuJoCo workcell; the only code that touches GL
# libmujoco dlopens its GL entry points from whatever the process already has, so this links
# libOSMesa only (never libGL or libEGL), which makes MuJoCo pick OSMesaGetProcAddress
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
find_library(OSMESA_LIBRARY OSMesa)
if(NOT OSMESA_INCLUDE_DIR OR NOT OSMESA_LIBRARY)
  message(FATAL_ERROR "workcell render needs OSMesa (Debian: apt-get install libosmesa6-dev)")
endif()
if(NOT TARGET workcell_osmesa)
  add_library(workcell_osmesa UNKNOWN IMPORTED)
  set_target_properties(workcell_osmesa PROPERTIES
    IMPORTED_LOCATION "${OSMESA_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${OSMESA_INCLUDE_DIR}")
endif()
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

add_library(workcell_render src/renderer.cpp src/auto_camera.cpp src/contact_sheet.cpp src/frame_recorder.cpp
  src/recorder_observer.cpp)
add_library(workcell::render ALIAS workcell_render)
target_include_directories(workcell_render PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(workcell_render PUBLIC workcell::mujoco workcell::episode PRIVATE workcell_osmesa PNG::PNG Threads::Threads)
workcell_warnings(workcell_render)

if(WORKCELL_BUILD_TESTS)
  find_package(GTest)
  include(GoogleTest)
  if(TARGET GTest::gtest_main)
    add_executable(workcell_render_tests tests/render_test.cpp)
    # the tests read PNGs back with libpng
    target_link_libraries(workcell_render_tests PRIVATE workcell::render workcell::sim PNG::PNG GTest::gtest_main)
    workcell_warnings(workcell_render_tests)
    gtest_discover_tests(workcell_render_tests DISCOVERY_TIMEOUT 60)
  endif()
endif()

if(WORKCELL_BUILD_BENCH)
  find_package(benchmark)
  if(TARGET benchmark::benchmark)
    add_executable(workcell_render_bench bench/render_bench.cpp)
    # the bare-loop baseline drives OSMesa and mjr_* directly
    target_link_libraries(workcell_render_bench PRIVATE workcell::render workcell::sim workcell_osmesa benchmark::benchmark)
    workcell_warnings(workcell_render_bench)
  endif()
endif()
