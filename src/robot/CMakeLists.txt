# The robot area: URDF/MJCF import (COLLADA through Assimp), kinematic chains, IK, grippers and
# motion planning (OMPL). It knows nothing of jobs, episodes or the scene.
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
add_library(workcell_robot urdf_to_mjcf.cpp import.cpp import_urdf.cpp import_mjcf.cpp mesh_assets.cpp collada.cpp
  report.cpp arm.cpp joint_planner.cpp)
add_library(workcell::robot ALIAS workcell_robot)
target_include_directories(workcell_robot PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(workcell_robot PUBLIC workcell::mujoco Eigen3::Eigen
  PRIVATE PkgConfig::URDFDOM tinyxml2::tinyxml2 workcell_ompl assimp::assimp)
workcell_warnings(workcell_robot)
