find_package(Eigen3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
add_library(workcell_sim urdf_to_mjcf.cpp robot_import.cpp robot_import_urdf.cpp robot_import_mjcf.cpp mesh_assets.cpp robot_report.cpp scene.cpp arm_controller.cpp primitives.cpp physics_executor.cpp
  separation.cpp scene_check.cpp registration.cpp scene_cache.cpp contact_monitor.cpp)
add_library(workcell::sim ALIAS workcell_sim)
target_include_directories(workcell_sim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(workcell_sim PUBLIC workcell::mujoco workcell::human Eigen3::Eigen workcell::episode workcell::job
  PRIVATE PkgConfig::URDFDOM tinyxml2::tinyxml2)
# models are found at run time (sim::modelsDir): these are only the last places it looks
include(GNUInstallDirs)
target_compile_definitions(workcell_sim PRIVATE
  WORKCELL_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  WORKCELL_INSTALL_MODELS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/workcell/models")
workcell_warnings(workcell_sim)
