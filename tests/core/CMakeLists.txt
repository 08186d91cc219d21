# Core unit tests mirror core/ headers: tests/core/<header>_test.cpp.
file(GLOB core_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(core_tests ${core_test_sources})
target_link_libraries(core_tests PRIVATE ssm_core ssm_warnings GTest::gtest_main GTest::gmock)
target_compile_definitions(core_tests PRIVATE SSM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(core_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
