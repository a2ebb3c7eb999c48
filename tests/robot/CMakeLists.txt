# robot import (URDF/MJCF arms, meshes, package:// lookup, tool frames) against synthetic models and the
# fixtures; links the robot area alone, without the scene or the executor
add_executable(workcell_robot_tests import_test.cpp)
target_link_libraries(workcell_robot_tests PRIVATE workcell::robot GTest::gtest_main GTest::gmock)
target_compile_definitions(workcell_robot_tests PRIVATE
  WORKCELL_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/tests/fixtures" WORKCELL_MODELS_DIR_FOR_TESTS="${PROJECT_SOURCE_DIR}/models")
workcell_warnings(workcell_robot_tests)
gtest_discover_tests(workcell_robot_tests DISCOVERY_TIMEOUT 60)
