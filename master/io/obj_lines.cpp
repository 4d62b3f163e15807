#include "master/io/obj_lines.h"

#include <charconv>
#include <cmath>

#include "master/io/file_bytes.h"
#include "master/io/text_cursor.h"

namespace fc {

LineSet read_obj_lines(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  TextCursor c(text, path);
  std::vector<glm::vec3> verts;
  std::vector<std::vector<std::int64_t>> lines;  // indices as written, resolved below
  std::vector<std::size_t> line_of;              // file line of each `l` record
  std::vector<std::size_t> verts_before;         // vertices defined before each `l` record
  while (c.remaining() > 0) {
    const std::size_t at = c.line();
    std::string_view l = c.rest_of_line();
    const std::size_t hash = l.find('#');
    if (hash != std::string_view::npos) l = l.substr(0, hash);
    TextCursor t(l, path);
    const std::string_view kw = t.token();
    auto fail = [&](const std::string& msg) { throw InputError(path, at, msg); };
    if (kw == "v") {
      glm::vec3 p;
      for (int k = 0; k < 3; ++k) {
        const std::string_view tok = t.token();
        if (tok.empty()) fail("vertex needs 3 coordinates");
        const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), p[k]);
        if (ec != std::errc() || end != tok.data() + tok.size()) fail("'" + std::string(tok) + "' is not a number");
        if (!std::isfinite(p[k])) fail("vertex coordinate '" + std::string(tok) + "' is not finite");
      }
      verts.push_back(p);
    } else if (kw == "l") {
      std::vector<std::int64_t> idx;
      for (std::string_view tok = t.token(); !tok.empty(); tok = t.token()) {
        const std::string_view num = tok.substr(0, tok.find('/'));
        std::int64_t i = 0;
        const auto [end, ec] = std::from_chars(num.data(), num.data() + num.size(), i);
        if (ec != std::errc() || end != num.data() + num.size() || i == 0) fail("bad vertex index '" + std::string(tok) + "'");
        idx.push_back(i);
      }
      if (idx.size() < 2) fail("a line needs at least 2 vertices");
      lines.push_back(std::move(idx));
      line_of.push_back(at);
      verts_before.push_back(verts.size());
    }
  }
  LineSet s;
  for (std::size_t l = 0; l < lines.size(); ++l) {
    for (std::int64_t i : lines[l]) {
      // Negative indices count back from the last vertex defined before this record.
      const std::int64_t r = i > 0 ? i - 1 : std::int64_t(verts_before[l]) + i;
      if (r < 0 || r >= std::int64_t(verts.size())) {
        throw InputError(path, line_of[l], "vertex index " + std::to_string(i) + " is out of range (" + std::to_string(verts.size()) + " vertices)");
      }
      s.positions.push_back(verts[std::size_t(r)]);
    }
    s.offsets.push_back(std::uint32_t(s.positions.size()));
  }
  return s;
}

}  // namespace fc
