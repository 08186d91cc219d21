# Tests of the tools, one folder per tool (tests/tools/<tool>/), built into one
# binary where their headers allow (one link on a 2-core machine); ssm_calc's
# tests run its binary and have their own. Test helper programs used by the launch tests live here too.
include(GoogleTest)

# health_beacon: a tiny process that publishes HEALTH, for the launch tests.
add_executable(health_beacon health_beacon.cpp)
target_link_libraries(health_beacon PRIVATE ssm_common ssm_warnings PkgConfig::LCM)

# <tool folder>:<library the tests link>: a tool's tests are built only when
# the tool is (ssm_calibrate and ssm_viewer need PCL and OpenCV).
set(tool_tests
  ssm_report:ssm_report_lib ssm_viewer:ssm_viewer_lib ssm_keygen:ssm_keygen_lib
  ssm_calibrate:ssm_calibrate_lib)
set(tools_test_sources "")
set(tools_test_libs "")
set(skipped "")
foreach(entry IN LISTS tool_tests)
  string(REPLACE ":" ";" pair ${entry})
  list(GET pair 0 tool)
  list(GET pair 1 lib)
  if(TARGET ${lib})
    list(APPEND tools_test_libs ${lib})
  else()
    list(APPEND skipped ${tool})
  endif()
endforeach()
foreach(entry IN LISTS tool_tests)
  string(REPLACE ":" ";" pair ${entry})
  list(GET pair 0 tool)
  if(NOT tool IN_LIST skipped)
    file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}/*_test.cpp)
    list(APPEND tools_test_sources ${srcs})
  endif()
endforeach()
list(REMOVE_DUPLICATES tools_test_sources)
add_executable(tools_tests ${tools_test_sources})
target_link_libraries(tools_tests PRIVATE ${tools_test_libs} ssm_tracker_lib ssm_logger_apps ssm_test_util
  ssm_warnings GTest::gtest_main)
target_compile_definitions(tools_tests PRIVATE
  SSM_REPORT_BIN="$<TARGET_FILE:ssm_report>"
  SSM_KEYGEN_BIN="$<TARGET_FILE:ssm_keygen>"
  SSM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(tools_tests ssm_report ssm_keygen)
if(TARGET ssm_viewer)
  target_compile_definitions(tools_tests PRIVATE SSM_VIEWER_BIN="$<TARGET_FILE:ssm_viewer>")
  add_dependencies(tools_tests ssm_viewer)
endif()
gtest_discover_tests(tools_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# ssm_retrack and track_compare: their own binary (their headers share names
# with ssm_report's, e.g. lcm_convert.hpp, so one include path cannot serve both).
if(TARGET ssm_retrack_lib AND TARGET track_compare_lib)
  file(GLOB retrack_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ssm_retrack/*_test.cpp)
  add_executable(retrack_tests ${retrack_test_sources})
  target_link_libraries(retrack_tests PRIVATE ssm_retrack_lib track_compare_lib ssm_tracker_lib ssm_test_util
    ssm_warnings GTest::gtest_main)
  target_compile_definitions(retrack_tests PRIVATE SSM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(retrack_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()

add_subdirectory(ssm_calc)

# ssm_import: its own binary (a bag built in the test; runs the tool for the exit status).
if(TARGET ssm_import_lib)
  file(GLOB import_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ssm_import/*_test.cpp)
  add_executable(import_tests ${import_test_sources})
  target_link_libraries(import_tests PRIVATE ssm_import_lib ssm_test_util ssm_warnings GTest::gtest_main)
  target_compile_definitions(import_tests PRIVATE SSM_IMPORT_BIN="$<TARGET_FILE:ssm_import>")
  add_dependencies(import_tests ssm_import)
  gtest_discover_tests(import_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()

# ssm_train_legs: its own binary (OpenCV's ml through the classifier; bags from ssm_import's test writer).
if(TARGET ssm_train_legs_lib)
  file(GLOB train_legs_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ssm_train_legs/*_test.cpp)
  add_executable(train_legs_tests ${train_legs_test_sources})
  target_include_directories(train_legs_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/ssm_import)
  target_link_libraries(train_legs_tests PRIVATE ssm_train_legs_lib ssm_warnings GTest::gtest_main)
  target_compile_definitions(train_legs_tests PRIVATE SSM_TRAIN_LEGS_BIN="$<TARGET_FILE:ssm_train_legs>")
  add_dependencies(train_legs_tests ssm_train_legs)
  gtest_discover_tests(train_legs_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()
