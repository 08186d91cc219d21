# Unit tests of the LCM wire format (schema parser, generic decoder).
file(GLOB wire_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(lcm_wire_tests ${wire_test_sources})
target_link_libraries(lcm_wire_tests PRIVATE ssm_lcm_wire ssm_warnings GTest::gtest_main)
target_compile_definitions(lcm_wire_tests PRIVATE SSM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(lcm_wire_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
