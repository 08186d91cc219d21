# Process plumbing shared by every executable (LCM, flags, signals, HEALTH).
# Not part of core/: it knows about LCM and about time.
# ssm_json: the project's JSON output conventions (json_writer.hpp), on its own
# so that the log library uses it without the rest of common.
add_library(ssm_json STATIC src/json_writer.cpp)
target_include_directories(ssm_json PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ssm_json PUBLIC nlohmann_json::nlohmann_json PRIVATE ssm_warnings)

file(GLOB common_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM common_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/json_writer.cpp)
add_library(ssm_common STATIC ${common_sources})
target_include_directories(ssm_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ssm_common
  PUBLIC ssm_core ssm_lcmtypes ssm_json CLI11::CLI11 spdlog::spdlog Threads::Threads
  PRIVATE ssm_warnings)
