# Benchmarks (Google Benchmark): one folder per area, each with its own CMakeLists.
file(GLOB bench_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${bench_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_executable(bench_cola_b devices/cola_b_bench.cpp)
target_link_libraries(bench_cola_b PRIVATE ssm_core benchmark::benchmark ssm_warnings)
