# robot_bridge process tests: BridgeApp on memq:// LCM against a fake
# controller on a real TCP socket, time from a ManualClock.
file(GLOB robot_bridge_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(robot_bridge_tests ${robot_bridge_test_sources})
target_link_libraries(robot_bridge_tests PRIVATE robot_bridge_lib ssm_test_util ssm_warnings GTest::gtest_main)
target_compile_definitions(robot_bridge_tests PRIVATE SSM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(robot_bridge_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
