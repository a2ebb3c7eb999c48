# the small MuJoCo layer: RAII handles, scene compile through the VFS, the message sink
include(${PROJECT_SOURCE_DIR}/cmake/FindMuJoCoLib.cmake)
add_library(workcell_mujoco INTERFACE)
add_library(workcell::mujoco ALIAS workcell_mujoco)
target_include_directories(workcell_mujoco INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(workcell_mujoco INTERFACE MuJoCo_mujoco_lib)
