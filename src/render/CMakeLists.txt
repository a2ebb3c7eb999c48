# offscreen rendering of the MuJoCo workcell; the only code that touches GL
# libmujoco dlopens its GL entry points from whatever the process already has, so this links
# libOSMesa only (never libGL or libEGL), which makes MuJoCo pick OSMesaGetProcAddress
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
find_library(OSMESA_LIBRARY OSMesa)
if(NOT OSMESA_INCLUDE_DIR OR NOT OSMESA_LIBRARY)
  message(FATAL_ERROR "workcell render needs OSMesa (Debian: apt-get install libosmesa6-dev)")
endif()
if(NOT TARGET workcell_osmesa)
  add_library(workcell_osmesa UNKNOWN IMPORTED GLOBAL)
  set_target_properties(workcell_osmesa PROPERTIES
    IMPORTED_LOCATION "${OSMESA_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${OSMESA_INCLUDE_DIR}")
endif()
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

add_library(workcell_render renderer.cpp auto_camera.cpp contact_sheet.cpp frame_recorder.cpp recorder_observer.cpp)
add_library(workcell::render ALIAS workcell_render)
target_include_directories(workcell_render PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(workcell_render PUBLIC workcell::mujoco workcell::exec PRIVATE workcell_osmesa PNG::PNG Threads::Threads)
workcell_warnings(workcell_render)
