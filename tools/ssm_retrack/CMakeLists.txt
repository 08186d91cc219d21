# ssm_retrack: offline re-tracking of a log with any tracker implementation.
add_library(ssm_retrack_lib STATIC retrack.cpp scan_decode.cpp)
target_include_directories(ssm_retrack_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ssm_retrack_lib PUBLIC ssm_tracker_lib ssm_logio PRIVATE ssm_warnings)
add_executable(ssm_retrack main.cpp)
target_link_libraries(ssm_retrack PRIVATE ssm_retrack_lib ssm_warnings)
