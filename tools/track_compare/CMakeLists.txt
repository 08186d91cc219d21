# track_compare: tracker comparison against ground truth (metric core in core/track_metrics).
add_library(track_compare_lib STATIC track_compare.cpp)
target_include_directories(track_compare_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(track_compare_lib PUBLIC ssm_core ssm_logio ssm_lcmtypes PRIVATE ssm_common ssm_json ssm_warnings)
add_executable(track_compare main.cpp)
target_link_libraries(track_compare PRIVATE track_compare_lib ssm_common ssm_warnings)
