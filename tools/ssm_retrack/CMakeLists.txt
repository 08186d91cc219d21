# ssm_retrack: offline re-tracking of a log with any tracker implementation.
add_library(ssm_retrack_lib STATIC retrack.cpp scan_decode.cpp)
target_include_directories(ssm_retrack_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ssm_retrack_lib PUBLIC ssm_tracker_lib ssm_logio PRIVATE ssm_warnings)
# Ego-motion from the scans (scan odometry) is PCL's ICP: only with PCL.
if(TARGET ssm_core_pcl)
  target_link_libraries(ssm_retrack_lib PRIVATE ssm_core_pcl)
  target_compile_definitions(ssm_retrack_lib PRIVATE SSM_RETRACK_SCAN_ODOMETRY=1)
endif()
add_executable(ssm_retrack main.cpp)
target_link_libraries(ssm_retrack PRIVATE ssm_retrack_lib ssm_warnings)
