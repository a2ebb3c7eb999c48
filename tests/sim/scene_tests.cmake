# scene / urdf converter tests (included from tests/sim/CMakeLists.txt)
add_executable(workcell_scene_tests ${CMAKE_CURRENT_LIST_DIR}/scene_test.cpp ${CMAKE_CURRENT_LIST_DIR}/scene_check_test.cpp)
target_link_libraries(workcell_scene_tests PRIVATE workcell::sim GTest::gtest_main)
target_compile_definitions(workcell_scene_tests PRIVATE WORKCELL_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/tests/fixtures")
workcell_warnings(workcell_scene_tests)
gtest_discover_tests(workcell_scene_tests DISCOVERY_TIMEOUT 60)

# robot import (URDF/MJCF arms, meshes, package:// lookup) against synthetic models and the fixtures
add_executable(workcell_robot_import_tests ${CMAKE_CURRENT_LIST_DIR}/robot_import_test.cpp)
target_link_libraries(workcell_robot_import_tests PRIVATE workcell::sim GTest::gtest_main GTest::gmock)
target_compile_definitions(workcell_robot_import_tests PRIVATE
  WORKCELL_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/tests/fixtures" WORKCELL_MODELS_DIR_FOR_TESTS="${PROJECT_SOURCE_DIR}/models")
workcell_warnings(workcell_robot_import_tests)
gtest_discover_tests(workcell_robot_import_tests DISCOVERY_TIMEOUT 60)
