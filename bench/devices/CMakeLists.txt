# Device-layer benchmarks: CoLa-A parse (driver side), telegram synthesis (sim
# side). sim_cpu_load.sh measures ssm_sim's CPU load with two 25 Hz scanners.
if(TARGET ssm_sim_lib)
  add_executable(bench_cola_a cola_parse_bench.cpp)
  target_link_libraries(bench_cola_a PRIVATE ssm_sim_lib ssm_core benchmark::benchmark ssm_warnings)
  target_compile_definitions(bench_cola_a PRIVATE SSM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
# SCIP 2.0: parse + decode of one 1081-step MD/ME scan (driver side).
add_executable(bench_scip2 scip2_bench.cpp)
target_link_libraries(bench_scip2 PRIVATE ssm_core benchmark::benchmark ssm_warnings)
