# scanner_driver process-level tests: the app against an in-test TCP scanner,
# LCM over memq:// (in-process), a ManualClock; --device's lookup and the
# executable's answer to an unknown device.
add_executable(scanner_driver_tests driver_app_test.cpp device_option_test.cpp)
target_link_libraries(scanner_driver_tests PRIVATE ssm_scanner_driver_lib ssm_test_util ssm_warnings GTest::gtest_main)
target_compile_definitions(scanner_driver_tests PRIVATE SSM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                       SCANNER_DRIVER_BIN="$<TARGET_FILE:scanner_driver>")
add_dependencies(scanner_driver_tests scanner_driver)
include(GoogleTest)
gtest_discover_tests(scanner_driver_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
