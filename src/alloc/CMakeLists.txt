add_library(workcell_alloc
  problem.cpp
  solver.cpp
  lsap_solver.cpp
  glpk_solver.cpp
  canonical.cpp
  availability_policy.cpp
  makespan.cpp)
add_library(workcell::alloc ALIAS workcell_alloc)
target_include_directories(workcell_alloc PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(workcell_alloc PRIVATE GLPK::GLPK)
target_compile_features(workcell_alloc PUBLIC cxx_std_20)
workcell_warnings(workcell_alloc)
