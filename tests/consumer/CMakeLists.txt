# A user of an installed workcell: scripts/consumer.sh builds this against a fresh install prefix.
cmake_minimum_required(VERSION 3.25)
project(workcell_consumer LANGUAGES CXX)
find_package(workcell 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE workcell::episode workcell::report)
# with the full install (CONSUMER_FULL=1), the physics areas must resolve and link too
if(CONSUMER_FULL)
  add_executable(consumer_sim sim.cpp)
  target_link_libraries(consumer_sim PRIVATE workcell::robot workcell::sim workcell::render)
  target_compile_definitions(consumer_sim PRIVATE CONSUMER_MODELS_DIR="${workcell_MODELS_DIR}")
endif()
