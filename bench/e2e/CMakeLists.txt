# End-to-end latency benchmark (target: scan utime to SSM_COMMAND p99 <= 2 ms): the analysis
# of a recorded pipeline run (run_e2e.sh records it). Not a Google Benchmark:
# the pipeline runs as separate processes, and the numbers come from the log.
add_library(ssm_e2e_latency STATIC e2e_analysis.cpp e2e_log.cpp e2e_report.cpp)
target_include_directories(ssm_e2e_latency PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ssm_e2e_latency PUBLIC ssm_lcmtypes PRIVATE ssm_common ssm_warnings)

add_executable(e2e_latency e2e_latency_main.cpp)
target_link_libraries(e2e_latency PRIVATE ssm_e2e_latency CLI11::CLI11 ssm_warnings)
