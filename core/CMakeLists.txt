# The pure core: algorithms and data types, no LCM, no sockets, no clocks.
# One static library per domain (core/include/ssm/core/<domain>/,
# core/src/<domain>/), linked along the dependency graph below; `ssm_core` is
# the umbrella that consumers link. Each domain may include and link only the
# domains it lists: cmake/CoreDomains.cmake checks both at configure time.
include(${CMAKE_SOURCE_DIR}/cmake/CoreDomains.cmake)

ssm_core_domain(base)
target_link_libraries(ssm_core_base
  PUBLIC Eigen3::Eigen yaml-cpp
  PRIVATE PkgConfig::SODIUM OpenSSL::Crypto)
ssm_core_domain(cell DEPENDS base)
# The safety logic depends on base and nothing else (no tracking, no cell,
# no devices): what decides STOP stays small enough to review as a whole.
ssm_core_domain(safety DEPENDS base)
# A device session executes the command the safety logic decided; a scanner
# link speaks the protocol the cell names for that scanner.
ssm_core_domain(devices DEPENDS base safety cell)
ssm_core_domain(tracking DEPENDS base cell)
# The leg classifier's random forest (leg_classifier.hpp).
find_package(OpenCV REQUIRED COMPONENTS core ml)
target_include_directories(ssm_core_tracking PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(ssm_core_tracking PRIVATE ${OpenCV_LIBS})
ssm_core_domain(sim DEPENDS base cell)
ssm_core_domain(evaluation DEPENDS base)

add_library(ssm_core INTERFACE)
target_link_libraries(ssm_core INTERFACE
  ssm_core_base ssm_core_cell ssm_core_devices ssm_core_safety
  ssm_core_tracking ssm_core_sim ssm_core_evaluation)

ssm_core_check_domains()

# PCL-based tracking parts (tracker `pcl` implementation, ICP) in their own
# library: PCL is slow to compile and the sanitizer job (core only) skips it.
if(NOT SSM_CORE_TESTS_ONLY)
  add_subdirectory(src/tracking/pcl)
endif()
