# Core unit tests mirror the core's domains: tests/core/<domain>/<header>_test.cpp.
# One binary for all of them (linking once is far cheaper on a 2-core machine).
file(GLOB_RECURSE core_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(core_tests ${core_test_sources})
target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(core_tests PRIVATE ssm_core ssm_warnings GTest::gtest_main GTest::gmock)
target_compile_definitions(core_tests PRIVATE SSM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(core_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The domain check itself: passes on the tree, fails on a forged dependency.
get_property(domain_spec GLOBAL PROPERTY SSM_CORE_DOMAIN_SPEC)
string(REPLACE ";" " " domain_spec "${domain_spec}")
add_test(NAME core_domain_check
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/domain_check_test.sh ${CMAKE_SOURCE_DIR} "${domain_spec}")
set_tests_properties(core_domain_check PROPERTIES LABELS unit)
