# End-to-end latency analysis (bench/e2e): matching and statistics on a
# hand-made LCM log with known latencies. Needs the bench tree.
if(NOT SSM_BUILD_BENCH)
  return()
endif()
include(GoogleTest)
add_executable(e2e_latency_tests e2e_latency_test.cpp)
target_link_libraries(e2e_latency_tests PRIVATE ssm_e2e_latency ssm_warnings GTest::gtest_main nlohmann_json::nlohmann_json)
gtest_discover_tests(e2e_latency_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
