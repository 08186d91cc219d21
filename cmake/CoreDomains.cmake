# Core domains: ssm_core_domain(<name> [DEPENDS <domain>...]) adds the static
# library ssm_core_<name> from core/src/<name>/*.cpp and records which other
# domains it may use. ssm_core_check_domains() then fails the configure step
# when
#   - a domain's library links a core domain it did not declare, or
#   - a header or source of a domain includes "ssm/core/<other>/..." of a
#     domain it did not declare.
# So adding a dependency (e.g. safety on tracking) is a visible change to
# core/CMakeLists.txt, never an accident.

include(${CMAKE_CURRENT_LIST_DIR}/CoreIncludes.cmake)
set_property(GLOBAL PROPERTY SSM_CORE_DOMAINS "")

function(ssm_core_domain name)
  cmake_parse_arguments(arg "" "" "DEPENDS" ${ARGN})
  set(dir ${CMAKE_CURRENT_SOURCE_DIR})
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/src/${name}/*.cpp)
  add_library(ssm_core_${name} STATIC ${sources})
  target_include_directories(ssm_core_${name} PUBLIC ${dir}/include)
  target_link_libraries(ssm_core_${name} PRIVATE ssm_warnings)
  foreach(dep IN LISTS arg_DEPENDS)
    target_link_libraries(ssm_core_${name} PUBLIC ssm_core_${dep})
  endforeach()
  set_target_properties(ssm_core_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON
    SSM_DOMAIN_DEPENDS "${arg_DEPENDS}")
  set_property(GLOBAL APPEND PROPERTY SSM_CORE_DOMAINS ${name})
endfunction()

function(ssm_core_check_domains)
  set(dir ${CMAKE_CURRENT_SOURCE_DIR})
  set(problems "")
  set(spec "")
  get_property(domains GLOBAL PROPERTY SSM_CORE_DOMAINS)
  foreach(name IN LISTS domains)
    get_target_property(allowed ssm_core_${name} SSM_DOMAIN_DEPENDS)
    if(NOT allowed)
      set(allowed "")
    endif()
    list(APPEND allowed ${name})
    # Links: only declared domains (third-party libraries are not checked).
    foreach(prop LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
      get_target_property(libs ssm_core_${name} ${prop})
      foreach(lib IN LISTS libs)
        if(lib MATCHES "^ssm_core_([a-z_]+)$" AND NOT CMAKE_MATCH_1 IN_LIST allowed)
          list(APPEND problems "ssm_core_${name} links ${lib}")
        elseif(lib MATCHES "^ssm_" AND NOT lib MATCHES "^ssm_core_" AND NOT lib STREQUAL "ssm_warnings")
          list(APPEND problems "ssm_core_${name} links ${lib} (core links no process code)")
        endif()
      endforeach()
    endforeach()
    string(REPLACE ";" "," deps_csv "${allowed}")
    list(APPEND spec "${name}:${deps_csv}")
  endforeach()
  # Includes: only headers of declared domains.
  ssm_core_include_problems(${dir} "${spec}" include_problems)
  list(APPEND problems ${include_problems})
  # For the test that the check works (tests/core/domain_check_test.sh).
  set_property(GLOBAL PROPERTY SSM_CORE_DOMAIN_SPEC "${spec}")
  if(problems)
    list(JOIN problems "\n  " text)
    message(FATAL_ERROR "core domain dependencies broken:\n  ${text}\n"
      "Declare the dependency in core/CMakeLists.txt if it is intended.")
  endif()
endfunction()
