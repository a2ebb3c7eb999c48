# The sim area: the physics executor. It assembles the scene from the robot area's arms and the
# human area's people, and owns zones, contacts and separation; it registers "physics".
add_library(workcell_sim scene.cpp primitives.cpp physics_executor.cpp separation.cpp scene_check.cpp registration.cpp scene_cache.cpp contact_monitor.cpp)
add_library(workcell::sim ALIAS workcell_sim)
target_include_directories(workcell_sim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(workcell_sim PUBLIC workcell::robot workcell::mujoco workcell::human workcell::exec workcell::job
  PRIVATE tinyxml2::tinyxml2)
# models are found at run time (sim::modelsDir): these are only the last places it looks
include(GNUInstallDirs)
target_compile_definitions(workcell_sim PRIVATE
  WORKCELL_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  WORKCELL_INSTALL_MODELS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/workcell/models")
workcell_warnings(workcell_sim)
