# Writes OUT (a .cpp) holding every shader in SOURCES as a raw string literal, so the flowcave
# binary carries its GLSL and needs no files at run time. Run by the build (cmake -P).
set(body "")
string(REPLACE "|" ";" SOURCES "${SOURCES}")
foreach(path ${SOURCES})
  get_filename_component(name ${path} NAME)
  file(READ ${path} text)
  string(APPEND body "  {\"${name}\", R\"flowcave_glsl(${text})flowcave_glsl\"},\n")
endforeach()
file(WRITE ${OUT}.tmp "// Generated from shaders/*.{vert,frag,comp} by embed_shaders.cmake. Do not edit.\n#include \"shaders/embedded_shaders.h\"\n\nnamespace fc {\n\nnamespace {\nconst EmbeddedShader kShaders[] = {\n${body}};\n}  // namespace\n\nstd::span<const EmbeddedShader> embedded_shaders() { return kShaders; }\n\n}  // namespace fc\n")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
