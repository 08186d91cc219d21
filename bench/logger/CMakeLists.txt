# Logger benchmarks: recorder throughput, index build and seek, dump rate.
add_executable(logger_bench logger_bench.cpp)
target_include_directories(logger_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/logger)
target_link_libraries(logger_bench PRIVATE ssm_logger_apps ssm_lcmtypes benchmark::benchmark ssm_warnings)
