#include "renderer/gl/program.h"

#include <regex>
#include <sstream>
#include <stdexcept>

#include "shaders/embedded_shaders.h"

namespace fc {

ShaderSource embedded_shader(std::string_view name) {
  for (const EmbeddedShader& s : embedded_shaders()) {
    if (s.name == name) return {s.name, s.text};
  }
  throw std::invalid_argument("no embedded shader '" + std::string(name) + "'");
}

std::string locate_shader_errors(std::string_view name, std::string_view log) {
  // Mesa: "0:12(3): error: ...", NVIDIA: "0(12) : error C0000: ...".
  static const std::regex line_re(R"(^\s*\d+[:(](\d+)[)(][^:]*:\s*(.*)$)");
  std::istringstream in{std::string(log)};
  std::string line, out;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, line_re)) out += std::string(name) + ":" + m[1].str() + ": " + m[2].str() + "\n";
    else if (!line.empty()) out += std::string(name) + ": " + line + "\n";
  }
  return out;
}

namespace {
GLenum stage_of(std::string_view name) {
  if (name.ends_with(".vert")) return GL_VERTEX_SHADER;
  if (name.ends_with(".frag")) return GL_FRAGMENT_SHADER;
  if (name.ends_with(".comp")) return GL_COMPUTE_SHADER;
  throw std::invalid_argument("shader '" + std::string(name) + "': unknown stage (use .vert, .frag or .comp)");
}

// Replaces each `#include "name"` line with that embedded shader (its own includes expanded
// too, to a small depth), followed by a #line directive so the driver's line numbers still
// count lines of the including file.
std::string expand_includes(const ShaderSource& s, std::string_view defines, int depth = 0) {
  if (depth > 8) throw std::runtime_error("shader '" + std::string(s.name) + "': includes nest deeper than 8 (a cycle?)");
  std::string out;
  std::size_t line = 1, at = 0;
  while (at < s.text.size()) {
    std::size_t end = s.text.find('\n', at);
    if (end == std::string_view::npos) end = s.text.size();
    const std::string_view l = s.text.substr(at, end - at);
    constexpr std::string_view directive = "#include \"";
    if (l.starts_with(directive) && l.size() > directive.size() && l.back() == '"') {
      const std::string_view name = l.substr(directive.size(), l.size() - directive.size() - 1);
      out += expand_includes(embedded_shader(name), {}, depth + 1);
      out += "#line " + std::to_string(line + 1) + "\n";
    } else {
      out += l;
      out += '\n';
      if (line == 1 && l.starts_with("#version") && !defines.empty()) {
        out += defines;
        out += "\n#line 2\n";
      }
    }
    at = end + 1;
    ++line;
  }
  return out;
}

}  // namespace

GlProgram link_program(const std::vector<ShaderSource>& stages, std::string_view defines) {
  GlProgram program = GlProgram::create();
  std::vector<GlShader> shaders;
  for (const ShaderSource& s : stages) {
    GlShader sh = GlShader::create_shader(stage_of(s.name));
    const std::string source = expand_includes(s, defines);
    const GLchar* text = source.data();
    const GLint length = GLint(source.size());
    glShaderSource(sh.get(), 1, &text, &length);
    glCompileShader(sh.get());
    GLint ok = 0;
    glGetShaderiv(sh.get(), GL_COMPILE_STATUS, &ok);
    if (!ok) {
      GLint n = 0;
      glGetShaderiv(sh.get(), GL_INFO_LOG_LENGTH, &n);
      std::string log(std::size_t(n > 0 ? n : 1), '\0');
      glGetShaderInfoLog(sh.get(), n, nullptr, log.data());
      throw std::runtime_error("shader compile failed:\n" + locate_shader_errors(s.name, log));
    }
    glAttachShader(program.get(), sh.get());
    shaders.push_back(std::move(sh));
  }
  glLinkProgram(program.get());
  GLint ok = 0;
  glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint n = 0;
    glGetProgramiv(program.get(), GL_INFO_LOG_LENGTH, &n);
    std::string log(std::size_t(n > 0 ? n : 1), '\0');
    glGetProgramInfoLog(program.get(), n, nullptr, log.data());
    std::string names;
    for (const ShaderSource& s : stages) names += (names.empty() ? "" : " + ") + std::string(s.name);
    throw std::runtime_error("program link failed (" + names + "): " + log);
  }
  return program;
}

GlProgram link_program(std::initializer_list<std::string_view> names, std::string_view defines) {
  std::vector<ShaderSource> stages;
  for (std::string_view n : names) stages.push_back(embedded_shader(n));
  return link_program(stages, defines);
}

GLuint ProgramCache::get(std::initializer_list<std::string_view> names, std::string_view defines) {
  std::string key(defines);
  for (std::string_view n : names) key += "|" + std::string(n);
  for (const auto& [k, p] : programs_)
    if (k == key) return p.get();
  programs_.emplace_back(key, link_program(names, defines));
  return programs_.back().second.get();
}

}  // namespace fc
