# ssm_health_wait: waits for (or lists) HEALTH messages; used by launch_scripts/ssm_launch.
add_executable(ssm_health_wait main.cpp)
target_link_libraries(ssm_health_wait PRIVATE ssm_common ssm_lcmtypes ssm_warnings PkgConfig::LCM)
