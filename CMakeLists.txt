cmake_minimum_required(VERSION 3.25)
project(workcell VERSION 0.1.0 LANGUAGES C CXX)

# tests and benchmarks on by default only when this is the top-level project
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(WORKCELL_TOP_LEVEL ON)
else()
  set(WORKCELL_TOP_LEVEL OFF)
endif()
option(WORKCELL_BUILD_TESTS "Build the GoogleTest suite" ${WORKCELL_TOP_LEVEL})
option(WORKCELL_BUILD_BENCH "Build the Google Benchmark binaries" ${WORKCELL_TOP_LEVEL})
# the BT engine, the allocator and nominal episodes build without MuJoCo; physics needs it
option(WORKCELL_WITH_SIM "Build the MuJoCo physics workcell" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(cmake/workcell_warnings.cmake)

# dependencies: Debian packages only
find_package(tinyxml2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
include(cmake/FindGLPK.cmake)

add_subdirectory(src/bt)
add_subdirectory(src/alloc)
add_subdirectory(src/report)
add_subdirectory(src/job)
add_subdirectory(src/episode)
if(WORKCELL_WITH_SIM)
  add_subdirectory(src/sim)
  # the only code that touches GL: offscreen rendering through OSMesa
  add_subdirectory(render)
endif()
add_subdirectory(src/cli)

if(WORKCELL_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WORKCELL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
