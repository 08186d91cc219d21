# Monitor decision benchmark (target: 10 humans x 4 robot circles <= 20 us).
add_executable(bench_monitor_decision monitor_decision_bench.cpp)
target_link_libraries(bench_monitor_decision PRIVATE ssm_core benchmark::benchmark ssm_warnings)
