# scanner_driver: SICK CoLa-A over TCP -> laser_scan_t (scanner_driver/README.md).
add_library(ssm_scanner_driver_lib STATIC driver_app.cpp lcm_convert.cpp)
target_include_directories(ssm_scanner_driver_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ssm_scanner_driver_lib PUBLIC ssm_core ssm_common ssm_lcmtypes PkgConfig::LCM PRIVATE ssm_warnings)

add_executable(scanner_driver main.cpp)
target_link_libraries(scanner_driver PRIVATE ssm_scanner_driver_lib ssm_warnings)
