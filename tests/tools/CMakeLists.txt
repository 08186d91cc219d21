# Tests of the tools (report, viewer, launcher) and test helper programs.
include(GoogleTest)

# health_beacon: a tiny process that publishes HEALTH, for the launch tests.
add_executable(health_beacon health_beacon.cpp)
target_link_libraries(health_beacon PRIVATE ssm_common ssm_warnings PkgConfig::LCM)

set(tools_test_sources report_app_test.cpp)
set(tools_test_libs ssm_report_lib)
if(TARGET ssm_viewer_lib AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/viewer_render_test.cpp)
  list(APPEND tools_test_sources viewer_render_test.cpp)
  list(APPEND tools_test_libs ssm_viewer_lib)
endif()
if(TARGET ssm_launch_lib AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/launch_config_test.cpp)
  list(APPEND tools_test_sources launch_config_test.cpp)
  list(APPEND tools_test_libs ssm_launch_lib)
endif()
add_executable(tools_tests ${tools_test_sources})
target_link_libraries(tools_tests PRIVATE ${tools_test_libs} ssm_warnings GTest::gtest_main)
target_compile_definitions(tools_tests PRIVATE
  SSM_REPORT_BIN="$<TARGET_FILE:ssm_report>"
  SSM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(TARGET ssm_viewer)
  target_compile_definitions(tools_tests PRIVATE SSM_VIEWER_BIN="$<TARGET_FILE:ssm_viewer>")
  add_dependencies(tools_tests ssm_viewer)
endif()
add_dependencies(tools_tests ssm_report)
gtest_discover_tests(tools_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
