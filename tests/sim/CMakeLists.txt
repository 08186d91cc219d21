# Simulator device tests over real loopback TCP (no LCM).
add_executable(sim_tests scanner_server_test.cpp ur_server_test.cpp wake_plan_test.cpp)
target_link_libraries(sim_tests PRIVATE ssm_sim_lib ssm_warnings GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE SSM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(sim_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
