# logger/: record, replay, inspect, verify and cut LCM logs (see README.md).

# The .lcm texts, embedded so the log tools decode every type they were built with.
file(GLOB lcm_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lcmtypes/*.lcm)
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_lcmtypes.cpp)
add_custom_command(
  OUTPUT ${embedded_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded_cpp} "-DSOURCES=${lcm_files}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_lcm.cmake
  DEPENDS ${lcm_files} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_lcm.cmake
  COMMENT "Embedding lcmtypes/*.lcm for the log tools"
  VERBATIM)

add_subdirectory(wire)

# ssm_logio: reading, writing and decoding logs; for every tool that reads logs.
add_library(ssm_logio STATIC
  src/event_format.cpp src/log_reader.cpp src/log_writer.cpp src/log_select.cpp src/channel_filter.cpp
  src/lcm_types.cpp src/log_tools.cpp src/log_verify.cpp src/event_queue.cpp src/lcm_url.cpp ${embedded_cpp})
target_include_directories(ssm_logio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ssm_logio PUBLIC ssm_core ssm_lcm_wire PkgConfig::LCM Threads::Threads PRIVATE ssm_json ssm_warnings)

# The recorder and replayer apps (they publish HEALTH and re-sign, so they need ssm_common).
add_library(ssm_logger_apps STATIC src/recorder.cpp src/replayer.cpp src/resign.cpp)
target_link_libraries(ssm_logger_apps PUBLIC ssm_logio ssm_common PRIVATE ssm_warnings)

add_executable(ssm_logger ssm_logger_main.cpp)
target_link_libraries(ssm_logger PRIVATE ssm_logger_apps ssm_warnings)
add_executable(ssm_replay ssm_replay_main.cpp)
target_link_libraries(ssm_replay PRIVATE ssm_logger_apps ssm_warnings)
add_executable(ssm_logtool ssm_logtool_main.cpp)
target_link_libraries(ssm_logtool PRIVATE ssm_logio ssm_common ssm_warnings)
