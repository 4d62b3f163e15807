#include "master/io/seed_file.h"

#include <charconv>
#include <cmath>

#include "master/io/file_bytes.h"
#include "master/io/text_cursor.h"

namespace fc {

std::vector<glm::vec3> read_seed_file(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  TextCursor c(text, path);
  std::vector<glm::vec3> seeds;
  while (c.remaining() > 0) {
    const std::size_t at = c.line();
    std::string l(c.rest_of_line());
    l = l.substr(0, l.find('#'));
    for (char& ch : l)
      if (ch == ',') ch = ' ';
    TextCursor t(l, path);
    if (t.at_end()) continue;
    glm::vec3 p;
    for (int k = 0; k < 3; ++k) {
      const std::string_view tok = t.token();
      if (tok.empty()) throw InputError(path, at, "a seed needs 3 coordinates, got " + std::to_string(k));
      const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), p[k]);
      if (ec != std::errc() || end != tok.data() + tok.size()) throw InputError(path, at, "'" + std::string(tok) + "' is not a number");
      if (!std::isfinite(p[k])) throw InputError(path, at, "coordinate '" + std::string(tok) + "' is not finite");
    }
    if (!t.at_end()) throw InputError(path, at, "more than 3 numbers on a seed line");
    seeds.push_back(p);
  }
  return seeds;
}

void write_seed_file(const std::filesystem::path& path, const std::vector<glm::vec3>& seeds) {
  write_file_atomic(path, [&](std::ostream& o) {
    char buf[32];
    o << "# flowcave seeds: x y z\n";
    for (const glm::vec3& p : seeds) {
      for (int k = 0; k < 3; ++k) {
        o.write(buf, std::to_chars(buf, buf + sizeof buf, p[k]).ptr - buf);
        o << (k < 2 ? ' ' : '\n');
      }
    }
  });
}

}  // namespace fc
