# PCL-using tracking code: one static library of a few translation units (PCL
# headers are slow to compile), kept out of ssm_core_tracking so that the
# sanitizer job (core only) never builds them. Its headers
# (ssm/core/tracking/pcl/) are PCL-free (plain std::vector<Point2>).
find_package(PCL 1.10 QUIET COMPONENTS common kdtree search segmentation registration)
if(NOT PCL_FOUND)
  message(WARNING "PCL not found: ssm_core_pcl (tracker --impl pcl, ICP calibration) not built")
  return()
endif()
add_library(ssm_core_pcl STATIC euclidean_clusters.cpp icp_registration.cpp scan_odometry.cpp)
target_include_directories(ssm_core_pcl SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(ssm_core_pcl PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(ssm_core_pcl PUBLIC ssm_core_tracking PRIVATE ${PCL_LIBRARIES} ssm_warnings)
