#pragma once
// The GLSL sources of shaders/, embedded at build time.
#include <span>
#include <string_view>

namespace fc {

struct EmbeddedShader {
  std::string_view name;  // file name, e.g. "mesh.frag"
  std::string_view text;
};

std::span<const EmbeddedShader> embedded_shaders();

}  // namespace fc
