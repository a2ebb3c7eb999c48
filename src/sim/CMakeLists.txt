find_package(Eigen3 REQUIRED)
# COLLADA meshes through Debian's libassimp-dev
find_package(assimp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
# OMPL (Debian's libompl-dev): its pkg-config file is broken (it asks for C++14 and a missing folder), so
# the header folder and the library are found directly
find_path(WORKCELL_OMPL_INCLUDE_DIR ompl/base/SpaceInformation.h PATH_SUFFIXES ompl-1.5 ompl REQUIRED)
find_library(WORKCELL_OMPL_LIBRARY ompl REQUIRED)
if(NOT TARGET workcell_ompl)
  add_library(workcell_ompl UNKNOWN IMPORTED GLOBAL)
  set_target_properties(workcell_ompl PROPERTIES IMPORTED_LOCATION "${WORKCELL_OMPL_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${WORKCELL_OMPL_INCLUDE_DIR}")
endif()
add_library(workcell_sim urdf_to_mjcf.cpp robot_import.cpp robot_import_urdf.cpp robot_import_mjcf.cpp mesh_assets.cpp collada.cpp robot_report.cpp scene.cpp arm_controller.cpp joint_planner.cpp primitives.cpp physics_executor.cpp
  separation.cpp scene_check.cpp registration.cpp scene_cache.cpp contact_monitor.cpp)
add_library(workcell::sim ALIAS workcell_sim)
target_include_directories(workcell_sim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(workcell_sim PUBLIC workcell::mujoco workcell::human Eigen3::Eigen workcell::episode workcell::job
  PRIVATE PkgConfig::URDFDOM tinyxml2::tinyxml2 workcell_ompl assimp::assimp)
# models are found at run time (sim::modelsDir): these are only the last places it looks
include(GNUInstallDirs)
target_compile_definitions(workcell_sim PRIVATE
  WORKCELL_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  WORKCELL_INSTALL_MODELS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/workcell/models")
workcell_warnings(workcell_sim)
