# Process-level tests of the tracker (memq:// LCM in-process). The tracker's
# tools (ssm_retrack, ssm_calibrate) have their tests under tests/tools/.
include(GoogleTest)
file(GLOB tracker_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(tracker_tests ${tracker_test_sources})
target_link_libraries(tracker_tests PRIVATE ssm_tracker_lib ssm_test_util ssm_warnings GTest::gtest_main)
target_compile_definitions(tracker_tests PRIVATE SSM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(tracker_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
