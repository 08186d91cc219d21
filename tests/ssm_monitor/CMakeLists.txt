# ssm_monitor process tests: the app over memq:// LCM with a ManualClock.
include(GoogleTest)
add_executable(ssm_monitor_tests monitor_app_test.cpp monitor_auth_test.cpp monitor_settings_test.cpp)
target_link_libraries(ssm_monitor_tests PRIVATE ssm_monitor_lib ssm_test_util ssm_warnings GTest::gtest_main)
target_compile_definitions(ssm_monitor_tests PRIVATE SSM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(ssm_monitor_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Used by tests/integration/test_monitor_process.sh.
add_executable(monitor_feed monitor_feed.cpp)
target_link_libraries(monitor_feed PRIVATE ssm_common ssm_core ssm_lcmtypes PkgConfig::LCM CLI11::CLI11 ssm_warnings)
