# Process plumbing shared by every executable (LCM, flags, signals, HEALTH).
# Not part of core/: it knows about LCM and about time.
file(GLOB common_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ssm_common STATIC ${common_sources})
target_include_directories(ssm_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ssm_common
  PUBLIC ssm_core ssm_lcmtypes CLI11::CLI11 spdlog::spdlog Threads::Threads
  PRIVATE ssm_warnings ssm_lcm_wire)
