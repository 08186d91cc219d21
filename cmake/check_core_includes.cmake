# cmake -DCORE_DIR=<dir> -DSPEC="safety:safety,base cell:cell,base" -P cmake/check_core_includes.cmake
# Fails (exit code 1) when a domain includes a header of a domain it may not use.
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/CoreIncludes.cmake)
string(REPLACE " " ";" SPEC "${SPEC}")
ssm_core_include_problems(${CORE_DIR} "${SPEC}" problems)
if(problems)
  list(JOIN problems "\n  " text)
  message(FATAL_ERROR "core domain dependencies broken:\n  ${text}")
endif()
message(STATUS "core domain includes: ok")
