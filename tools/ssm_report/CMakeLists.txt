# ssm_report: trial report (docs/DESIGN.md#trial-report-and-analysis-tools). The library holds everything but
# main() so that tests/tools can drive it.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(ssm_report_lib STATIC log_inputs.cpp lcm_convert.cpp report.cpp plot.cpp)
target_include_directories(ssm_report_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(ssm_report_lib PUBLIC ssm_common ssm_core ssm_lcmtypes PkgConfig::LCM ${OpenCV_LIBS}
  PRIVATE ssm_warnings)
add_executable(ssm_report main.cpp)
target_link_libraries(ssm_report PRIVATE ssm_report_lib ssm_warnings)
