# Debian's libmujoco-dev ships a CMake config whose target lists /usr/include/libqhull_r, a folder no
# installed package provides, so find_package(mujoco) fails; find the header and library directly
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
if(NOT TARGET MuJoCo_mujoco_lib)
  add_library(MuJoCo_mujoco_lib UNKNOWN IMPORTED)
  set_target_properties(MuJoCo_mujoco_lib PROPERTIES
    IMPORTED_LOCATION "${MUJOCO_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${MUJOCO_INCLUDE_DIR}")
endif()
