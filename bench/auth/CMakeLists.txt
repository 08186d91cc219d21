# Signing and verifying safety messages (docs/authentication.md; target <= 10 us each for a 1081-beam scan).
add_executable(bench_message_auth message_auth_bench.cpp)
target_link_libraries(bench_message_auth PRIVATE ssm_common ssm_core ssm_lcmtypes benchmark::benchmark ssm_warnings)
