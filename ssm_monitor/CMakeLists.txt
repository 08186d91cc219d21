# ssm_monitor: the SSM decision process (core::decide over LCM).
add_library(ssm_monitor_lib STATIC monitor_app.cpp monitor_settings.cpp lcm_convert.cpp)
target_include_directories(ssm_monitor_lib PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ssm_monitor_lib PUBLIC ssm_common ssm_core ssm_lcmtypes PkgConfig::LCM PRIVATE ssm_warnings)

add_executable(ssm_monitor main.cpp)
target_link_libraries(ssm_monitor PRIVATE ssm_monitor_lib ssm_warnings)
