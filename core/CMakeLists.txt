# The pure core: algorithms and data types. No LCM, no sockets, no clocks.
file(GLOB core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ssm_core STATIC ${core_sources})
target_include_directories(ssm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ssm_core
  PUBLIC Eigen3::Eigen yaml-cpp
  PRIVATE ssm_warnings PkgConfig::SODIUM OpenSSL::Crypto)
set_target_properties(ssm_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# PCL-based parts (tracker `pcl` implementation, ICP) in their own library.
if(NOT SSM_CORE_TESTS_ONLY)
  add_subdirectory(pcl)
endif()
