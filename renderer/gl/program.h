#pragma once
// Shader programs from the GLSL sources embedded at build time (shaders/). A compile or link
// error throws, naming the shader file and line as the driver reported them.
#include <string>
#include <string_view>
#include <vector>

#include "renderer/gl/gl_object.h"

namespace fc {

struct ShaderSource {
  std::string_view name;  // file name in shaders/, e.g. "mesh.frag"
  std::string_view text;
};

// The embedded shader called `name`; throws std::invalid_argument when there is none.
ShaderSource embedded_shader(std::string_view name);

// Compiles and links the named stages (stage from the extension: .vert, .frag, .comp).
// `defines` ("#define X 1\n" lines) go right after each stage's #version line.
GlProgram link_program(const std::vector<ShaderSource>& stages, std::string_view defines = {});
GlProgram link_program(std::initializer_list<std::string_view> names, std::string_view defines = {});

// Programs linked on first use and kept, keyed by their stages and defines: passes ask for
// the variant they need each frame without relinking.
class ProgramCache {
 public:
  GLuint get(std::initializer_list<std::string_view> names, std::string_view defines = {});

 private:
  std::vector<std::pair<std::string, GlProgram>> programs_;
};

// "mesh.frag:12: error: ..." from a driver log such as "0:12(3): error: ..." (Mesa) or
// "0(12) : error ..." (NVIDIA), for the shader `name`.
std::string locate_shader_errors(std::string_view name, std::string_view log);

}  // namespace fc
