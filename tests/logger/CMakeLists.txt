# Logger unit tests (one gtest binary; log_verify_test makes keys with ssm_keygen_lib) and the stress publisher test tool.
file(GLOB logger_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(logger_tests ${logger_test_sources})
target_link_libraries(logger_tests PRIVATE ssm_logger_apps ssm_keygen_lib ssm_lcmtypes ssm_test_util ssm_warnings
  GTest::gtest_main nlohmann_json::nlohmann_json)
include(GoogleTest)
gtest_discover_tests(logger_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Used by tests/integration/test_logger_*.sh and launch_scripts/demo_logger.sh.
add_executable(lcm_stress_publisher lcm_stress_publisher.cpp)
target_link_libraries(lcm_stress_publisher PRIVATE ssm_lcmtypes CLI11::CLI11 ssm_warnings)

add_subdirectory(wire)
