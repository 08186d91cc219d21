# ssm_lcm_wire: the LCM wire format without LCM itself: the .lcm schema parser
# and the generic decoder to JSON values (lcm_schema, lcm_json). Pure code, so
# the sanitizer job builds and tests it with the core.
add_library(ssm_lcm_wire STATIC src/lcm_schema.cpp src/lcm_json.cpp)
target_include_directories(ssm_lcm_wire PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ssm_lcm_wire PUBLIC nlohmann_json::nlohmann_json PRIVATE ssm_warnings)
set_target_properties(ssm_lcm_wire PROPERTIES POSITION_INDEPENDENT_CODE ON)
