# tracker: scans -> TRACKS / OCCLUSION (docs/DESIGN.md#tracker-pipeline). The library holds
# everything but main() so that tests and ssm_retrack reuse the same engine.
add_library(ssm_tracker_lib STATIC
  tracker_config.cpp lcm_convert.cpp frame_timer.cpp tracker_engine.cpp implementations.cpp
  tracker_app.cpp background_recording.cpp)
target_include_directories(ssm_tracker_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ssm_tracker_lib PUBLIC ssm_common ssm_core ssm_lcmtypes PkgConfig::LCM
  PRIVATE ssm_warnings)
if(TARGET ssm_core_pcl)
  target_link_libraries(ssm_tracker_lib PUBLIC ssm_core_pcl)
  target_compile_definitions(ssm_tracker_lib PRIVATE SSM_HAVE_PCL=1)
endif()
add_executable(tracker main.cpp)
target_link_libraries(tracker PRIVATE ssm_tracker_lib ssm_warnings)
