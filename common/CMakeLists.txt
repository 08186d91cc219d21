# Process plumbing shared by every executable (LCM, flags, signals, HEALTH).
# Not part of core/: it knows about LCM and about time.
add_library(ssm_common STATIC src/process.cpp src/process_memory.cpp src/health.cpp src/command_codec.cpp src/signed_channel.cpp src/auth_config.cpp
            src/json_writer.cpp)
target_include_directories(ssm_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ssm_common
  PUBLIC ssm_core ssm_lcmtypes CLI11::CLI11 spdlog::spdlog Threads::Threads
  PRIVATE ssm_warnings)
