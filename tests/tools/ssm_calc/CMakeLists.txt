# ssm_calc: runs the binary on arguments and small CSV files made by the tests.
include(GoogleTest)
add_executable(ssm_calc_tests ssm_calc_test.cpp)
target_link_libraries(ssm_calc_tests PRIVATE ssm_warnings GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(ssm_calc_tests PRIVATE SSM_CALC_BIN="$<TARGET_FILE:ssm_calc>")
add_dependencies(ssm_calc_tests ssm_calc)
gtest_discover_tests(ssm_calc_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
