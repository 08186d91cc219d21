# Unit tests: one gtest binary per area (linking once is far cheaper than once
# per file on a 2-core machine). Integration tests: scripts run by ctest inside
# a private network namespace (tests/integration/netns_run.sh).

# Test code itself is compiled without optimisation (the code under test, in
# the libraries, keeps the build's -O2): test files are 40 % of the build and
# each compiles in about half the time at -O0, and nothing a test does is
# heavy enough to notice. -DSSM_OPTIMISE_TESTS=ON to compile them like the rest.
option(SSM_OPTIMISE_TESTS "Compile test code with the build type's optimisation" OFF)
if(NOT SSM_OPTIMISE_TESTS)
  add_compile_options($<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O0>)
endif()

# ssm_add_integration_test(<name> <script> [args...]): label "integration".
function(ssm_add_integration_test name script)
  add_test(NAME ${name}
    COMMAND ${CMAKE_SOURCE_DIR}/tests/integration/netns_run.sh ${script} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS integration TIMEOUT 300
    ENVIRONMENT "SSM_BIN=${CMAKE_BINARY_DIR}/bin;SSM_SOURCE=${CMAKE_SOURCE_DIR};SSM_BUILD=${CMAKE_BINARY_DIR}")
endfunction()

# Header-only helpers shared by the process tests (#include "common/health_test_util.hpp").
add_library(ssm_test_util INTERFACE)
target_include_directories(ssm_test_util INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ssm_test_util INTERFACE ssm_lcmtypes PkgConfig::LCM GTest::gtest)

add_subdirectory(core)
# Core tests of the PCL part (tests/core/tracking/scan_odometry_test.cpp): in
# core_tests, linked with ssm_core_pcl when PCL is there; compiled empty
# otherwise (the sanitizer job builds tests/core alone, without PCL).
if(TARGET ssm_core_pcl)
  target_link_libraries(core_tests PRIVATE ssm_core_pcl)
  target_compile_definitions(core_tests PRIVATE SSM_HAVE_CORE_PCL=1)
endif()
foreach(dir common logger scanner_driver robot_bridge tracker ssm_monitor sim tools e2e integration launch)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
