# ssm_calc: separation distance, danger index and timing calibration (docs/DESIGN.md#trial-report-and-analysis-tools).
add_executable(ssm_calc main.cpp calc_separation.cpp calc_danger.cpp calc_timing.cpp)
target_include_directories(ssm_calc PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(ssm_calc PRIVATE ssm_core ssm_json CLI11::CLI11 ssm_warnings)
