# ssm_import: converts recordings of other systems (ROS 1 bags) to the project's LCM logs.
find_package(BZip2 REQUIRED)
add_library(ssm_import_lib STATIC bag_reader.cpp ros_msgs.cpp import.cpp)
target_include_directories(ssm_import_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ssm_import_lib PUBLIC ssm_logio ssm_lcmtypes ssm_common BZip2::BZip2 PRIVATE ssm_warnings)
add_executable(ssm_import main.cpp)
target_link_libraries(ssm_import PRIVATE ssm_import_lib ssm_warnings)
