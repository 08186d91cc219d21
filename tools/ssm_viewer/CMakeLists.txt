# ssm_viewer: live window and log rendering (docs/DESIGN.md#trial-report-and-analysis-tools).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio highgui)
add_library(ssm_viewer_lib STATIC render.cpp scene_builder.cpp log_render.cpp)
target_include_directories(ssm_viewer_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(ssm_viewer_lib PUBLIC ssm_core ssm_common ssm_lcmtypes PkgConfig::LCM ${OpenCV_LIBS} PRIVATE ssm_warnings)
add_executable(ssm_viewer main.cpp)
target_link_libraries(ssm_viewer PRIVATE ssm_viewer_lib ssm_common ssm_warnings)
