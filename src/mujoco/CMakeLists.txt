# the small MuJoCo layer: RAII handles, scene compile through the VFS, the message sink
include(${PROJECT_SOURCE_DIR}/cmake/FindMuJoCoLib.cmake)
add_library(workcell_mujoco handles.cpp compile.cpp messages.cpp faults.cpp schema.cpp geometry.cpp mesh_check.cpp)
add_library(workcell::mujoco ALIAS workcell_mujoco)
target_include_directories(workcell_mujoco PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(workcell_mujoco PUBLIC MuJoCo_mujoco_lib PRIVATE ${CMAKE_DL_LIBS})
workcell_warnings(workcell_mujoco)
