# cmake -DOUT=<file.cpp> -DSOURCES=<a.lcm;b.lcm> -P embed_lcm.cmake
# Writes the .lcm texts into a C++ source, so the log tools decode exactly
# the types they were built with.
set(body "// Generated from lcmtypes/*.lcm by logger/cmake/embed_lcm.cmake. Do not edit.\n")
string(APPEND body "#include <cstddef>\nnamespace ssm::logger::embedded {\n")
string(APPEND body "struct Source { const char* name; const char* text; };\n")
string(APPEND body "extern const Source kSources[];\nextern const std::size_t kSourceCount;\n")
string(APPEND body "const Source kSources[] = {\n")
set(count 0)
foreach(f ${SOURCES})
  file(READ ${f} text)
  get_filename_component(name ${f} NAME)
  string(APPEND body "  {\"${name}\", R\"lcm_text(${text})lcm_text\"},\n")
  math(EXPR count "${count} + 1")
endforeach()
string(APPEND body "};\nconst std::size_t kSourceCount = ${count};\n}  // namespace ssm::logger::embedded\n")
file(WRITE ${OUT}.tmp "${body}")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
