# Analysis tools: each subdirectory of tools/ with a CMakeLists.txt is one tool
# (ssm_report, ssm_viewer, ssm_launch, track_compare, ssm_calc, ...), added here
# so that tools can land independently.
file(GLOB tool_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT tool_dirs)
foreach(dir ${tool_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
