# ssm_lcm_types(<target> DIR <dir with .lcm files> [JAR <jar name>])
#
# Debian's LCM 1.3.1 has no CMake package and no lcm_wrap_types, so this runs
# lcm-gen once per .lcm file into the build tree (never the source tree) and
# wraps the headers in an INTERFACE library. With JAR it also compiles the Java
# classes into a jar next to the binaries, so lcm-spy can decode every message.
function(ssm_lcm_types target)
  cmake_parse_arguments(ARG "" "DIR;JAR" "" ${ARGN})
  find_program(LCM_GEN lcm-gen REQUIRED)
  file(GLOB lcm_files CONFIGURE_DEPENDS ${ARG_DIR}/*.lcm)
  set(cpp_out ${CMAKE_CURRENT_BINARY_DIR}/lcmgen/cpp)
  set(java_out ${CMAKE_CURRENT_BINARY_DIR}/lcmgen/java)
  set(headers "")
  set(java_sources "")
  foreach(f ${lcm_files})
    get_filename_component(name ${f} NAME_WE)
    # Package `ssm` is fixed for this project; lcm-gen names outputs after it.
    set(h ${cpp_out}/ssm/${name}.hpp)
    set(j ${java_out}/ssm/${name}.java)
    add_custom_command(
      OUTPUT ${h} ${j}
      COMMAND ${LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${cpp_out}
              --java --jpath ${java_out} ${f}
      DEPENDS ${f}
      COMMENT "lcm-gen ${name}.lcm"
      VERBATIM)
    list(APPEND headers ${h})
    list(APPEND java_sources ${j})
  endforeach()
  add_custom_target(${target}_gen DEPENDS ${headers})
  add_library(${target} INTERFACE)
  add_dependencies(${target} ${target}_gen)
  # SYSTEM: generated code is not ours to warn about.
  target_include_directories(${target} SYSTEM INTERFACE ${cpp_out})
  target_link_libraries(${target} INTERFACE PkgConfig::LCM)

  if(ARG_JAR)
    find_package(Java COMPONENTS Development)
    pkg_check_modules(LCM_JAVA lcm-java)
    if(Java_JAVAC_EXECUTABLE AND LCM_JAVA_FOUND)
      pkg_get_variable(lcm_classpath lcm-java classpath)
      set(jar ${CMAKE_BINARY_DIR}/share/java/${ARG_JAR})
      set(classes ${CMAKE_CURRENT_BINARY_DIR}/lcmgen/classes)
      add_custom_command(
        OUTPUT ${jar}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${classes} ${CMAKE_BINARY_DIR}/share/java
        COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${lcm_classpath} -d ${classes} ${java_sources}
        COMMAND ${Java_JAR_EXECUTABLE} cf ${jar} -C ${classes} .
        DEPENDS ${java_sources}
        COMMENT "Building ${ARG_JAR} for lcm-spy"
        VERBATIM)
      add_custom_target(${target}_jar ALL DEPENDS ${jar})
    else()
      message(WARNING "javac or lcm-java not found: ${ARG_JAR} for lcm-spy will not be built")
    endif()
  endif()
endfunction()
