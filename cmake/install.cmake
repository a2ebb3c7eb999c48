# Install rules and the CMake package of workcell: `find_package(workcell CONFIG REQUIRED)` from an install
# prefix gives the workcell:: targets. Included once from the top-level CMakeLists.txt, after every target
# is defined (install(TARGETS) needs the targets to exist).
#
#   component  targets                                  export file
#   core       workcell::bt alloc job exec episode report    workcellTargets.cmake (always)
#   sim        workcell::mujoco human robot sim render  workcellSimTargets.cmake (WORKCELL_WITH_SIM=ON)
#
# Two export sets so that a user of the MuJoCo-free core never needs MuJoCo, OSMesa or urdfdom installed:
# find_package(workcell COMPONENTS core) loads the first only; no COMPONENTS loads every installed one.
include_guard(GLOBAL)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(WORKCELL_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/workcell" CACHE STRING
    "Where workcellConfig.cmake is installed, relative to the prefix")
mark_as_advanced(WORKCELL_INSTALL_CMAKEDIR)

set(_workcell_core_areas bt alloc job exec episode report)
set(_workcell_sim_areas mujoco human robot sim render)
set(_workcell_components core)
if(WORKCELL_WITH_SIM)
  list(APPEND _workcell_components sim)
endif()

# workcell_bt is exported as workcell::bt, like its alias in the build; the include directory of the
# installed targets is their $<INSTALL_INTERFACE:include>
macro(_workcell_install_libs export areas)
  set(_targets "")
  foreach(_area IN LISTS ${areas})
    set_target_properties(workcell_${_area} PROPERTIES EXPORT_NAME ${_area})
    list(APPEND _targets workcell_${_area})
  endforeach()
  install(TARGETS ${_targets} EXPORT ${export}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT ${export} NAMESPACE workcell:: DESTINATION ${WORKCELL_INSTALL_CMAKEDIR})
endmacro()

# libraries (static unless BUILD_SHARED_LIBS) and their headers, one folder per area
_workcell_install_libs(workcellTargets _workcell_core_areas)
foreach(_area IN LISTS _workcell_core_areas)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/workcell/${_area}
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/workcell FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/include/workcell/version.hpp ${PROJECT_SOURCE_DIR}/include/workcell/hash.hpp
  ${PROJECT_SOURCE_DIR}/include/workcell/overloaded.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/workcell)
if(WORKCELL_WITH_SIM)
  _workcell_install_libs(workcellSimTargets _workcell_sim_areas)
  foreach(_area IN ITEMS mujoco human robot sim render)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/workcell/${_area}
      DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/workcell FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
  endforeach()
endif()

# the program, the data it reads at run time, the documents
install(TARGETS workcell RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/workcell/models)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/jobs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/workcell/jobs)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

# where the build found the dependencies without CMake configs: hints for the installed config
# (find_path/find_library results are cache variables, so the subdirectories' ones are seen here)
foreach(_var IN ITEMS GLPK_LIBRARY MUJOCO_LIBRARY OSMESA_LIBRARY)
  set(_dir "")
  if(${_var})
    get_filename_component(_dir "${${_var}}" DIRECTORY)
  endif()
  set(WORKCELL_HINT_${_var} "${_dir}")
endforeach()
set(WORKCELL_INSTALLED_COMPONENTS ${_workcell_components})
set(WORKCELL_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/workcell")
set(WORKCELL_INSTALL_DOCDIR "${CMAKE_INSTALL_DOCDIR}")
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/workcellConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/workcellConfig.cmake
  INSTALL_DESTINATION ${WORKCELL_INSTALL_CMAKEDIR}
  PATH_VARS WORKCELL_INSTALL_DATADIR WORKCELL_INSTALL_DOCDIR CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_BINDIR)
# SameMajorVersion: a request for 0.1 accepts any installed 0.x >= 0.1, never 1.x; a major version is
# where the C++ API may break, so AnyNewerVersion would accept an incompatible release
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/workcellConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/workcellConfig.cmake ${PROJECT_BINARY_DIR}/cmake/workcellConfigVersion.cmake
  DESTINATION ${WORKCELL_INSTALL_CMAKEDIR})

unset(_workcell_core_areas)
unset(_workcell_sim_areas)
unset(_workcell_components)
unset(_dir)
unset(_var)
unset(_area)
unset(_targets)
