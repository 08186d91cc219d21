# ssm_keygen: writes a new cell key file (docs/authentication.md).
# ssm_keygen_lib holds the logic so that tests/logger can test it directly.
add_library(ssm_keygen_lib STATIC key_gen.cpp)
target_include_directories(ssm_keygen_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ssm_keygen_lib PUBLIC ssm_core PRIVATE PkgConfig::SODIUM ssm_warnings)

add_executable(ssm_keygen main.cpp)
target_link_libraries(ssm_keygen PRIVATE ssm_keygen_lib CLI11::CLI11 ssm_warnings)
