# the person: body and proxy (MJCF, mocap), walk planner, skill runner (the human proxy of the physics workcell)
find_package(Eigen3 REQUIRED)
add_library(workcell_human body.cpp floor_map.cpp walk_planner.cpp skill_runner.cpp)
add_library(workcell::human ALIAS workcell_human)
target_include_directories(workcell_human PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(workcell_human PUBLIC workcell::mujoco Eigen3::Eigen workcell::job)
workcell_warnings(workcell_human)
