#include "core/glyph.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

namespace fc {

namespace {

constexpr float kTau = 2.f * std::numbers::pi_v<float>;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

// Points along the polygon through `corners` (closed), `n` in all, each corner kept and flat,
// the rest spread over the edges in proportion to their length.
Glyph resample_polygon(const std::vector<glm::vec2>& corners, int n, const char* name) {
  const int k = int(corners.size());
  require(n >= k, std::string(name) + " needs at least " + std::to_string(k) + " vertices, got " + std::to_string(n));
  std::vector<float> len(k);
  float total = 0.f;
  for (int i = 0; i < k; ++i) total += len[i] = glm::length(corners[(i + 1) % k] - corners[i]);
  // Extra points per edge by largest remainder, so the counts add up to n - k exactly.
  std::vector<int> extra(k);
  std::vector<std::pair<float, int>> rest;
  int given = 0;
  for (int i = 0; i < k; ++i) {
    const float want = float(n - k) * len[i] / total;
    extra[i] = int(want);
    given += extra[i];
    rest.push_back({want - float(extra[i]), i});
  }
  std::sort(rest.begin(), rest.end(), [](auto a, auto b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
  for (int r = 0; given < n - k; ++r, ++given) ++extra[rest[std::size_t(r)].second];
  Glyph g;
  for (int i = 0; i < k; ++i) {
    g.points.push_back(corners[i]);
    g.kinds.push_back(VertexKind::Flat);
    for (int j = 1; j <= extra[i]; ++j) {
      g.points.push_back(corners[i] + (corners[(i + 1) % k] - corners[i]) * (float(j) / float(extra[i] + 1)));
      g.kinds.push_back(VertexKind::Flat);  // straight edges: edge normals everywhere
    }
  }
  return g;
}

float cross2(glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; }

// Proper crossing or touching of segments ab and cd (shared endpoints of neighbours excluded by
// the caller).
bool segments_intersect(glm::vec2 a, glm::vec2 b, glm::vec2 c, glm::vec2 d) {
  const float d1 = cross2(b - a, c - a), d2 = cross2(b - a, d - a);
  const float d3 = cross2(d - c, a - c), d4 = cross2(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto on = [](glm::vec2 p, glm::vec2 q, glm::vec2 r, float cr) {  // r on segment pq, collinear
    return cr == 0.f && std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y && r.y <= std::max(p.y, q.y);
  };
  return on(a, b, c, d1) || on(a, b, d, d2) || on(c, d, a, d3) || on(c, d, b, d4);
}

}  // namespace

Glyph make_circle(int n) { return make_ellipse(n, 1.f, 1.f); }

Glyph make_ellipse(int n, float a, float b) {
  require(n >= 3, "ellipse needs at least 3 vertices, got " + std::to_string(n));
  require(a > 0.f && b > 0.f, "ellipse axes must be positive");
  Glyph g;
  for (int i = 0; i < n; ++i) {
    const float t = kTau * float(i) / float(n);
    g.points.push_back({a * std::cos(t), b * std::sin(t)});
    g.kinds.push_back(VertexKind::Smooth);
  }
  return g;
}

Glyph make_triangle(int n) {
  std::vector<glm::vec2> c;
  for (int i = 0; i < 3; ++i) {
    const float t = kTau * float(i) / 3.f + 0.25f * kTau;
    c.push_back({std::cos(t), std::sin(t)});
  }
  return resample_polygon(c, n, "triangle");
}

Glyph make_quad(int n) { return resample_polygon({{1, -1}, {1, 1}, {-1, 1}, {-1, -1}}, n, "quad"); }

Glyph make_star(int n, float inner) {
  require(n >= 6 && n % 2 == 0, "star needs an even vertex count of at least 6, got " + std::to_string(n));
  require(inner > 0.f && inner < 1.f, "star inner radius must be in (0, 1)");
  Glyph g;
  for (int i = 0; i < n; ++i) {
    const float t = kTau * float(i) / float(n);
    const float r = i % 2 ? inner : 1.f;
    g.points.push_back({r * std::cos(t), r * std::sin(t)});
    g.kinds.push_back(VertexKind::Flat);
  }
  return g;
}

Glyph make_ribbon(int n, float thickness) {
  require(n >= 4 && n % 2 == 0, "ribbon needs an even vertex count of at least 4, got " + std::to_string(n));
  require(thickness > 0.f, "ribbon thickness must be positive");
  // Laid out like make_circle (counter-clockwise from (1, 0)) so the two morph without
  // crossing: the edge at y = +1, the upper side right to left, the edge at y = -1, the lower
  // side left to right. The sides carry equidistant smooth vertices (§5.1).
  Glyph g;
  const int side = n / 2 - 1;
  const float h = 0.5f * thickness;
  auto y_at = [&](int i) { return 1.f - 2.f * float(i + 1) / float(side + 1); };  // i = 0 nearest y = +1
  g.points.push_back({1.f, 0.f});
  g.kinds.push_back(VertexKind::Flat);
  for (int i = 0; i < side; ++i) {
    g.points.push_back({y_at(i), h});
    g.kinds.push_back(VertexKind::Smooth);
  }
  g.points.push_back({-1.f, 0.f});
  g.kinds.push_back(VertexKind::Flat);
  for (int i = side - 1; i >= 0; --i) {
    g.points.push_back({y_at(i), -h});
    g.kinds.push_back(VertexKind::Smooth);
  }
  return g;
}

float signed_area2(const Glyph& g) {
  float a = 0.f;
  const std::size_t n = g.points.size();
  for (std::size_t i = 0; i < n; ++i) a += cross2(g.points[i], g.points[(i + 1) % n]);
  return a;
}

float bounding_radius(const Glyph& g) {
  float r = 0.f;
  for (glm::vec2 p : g.points) r = std::max(r, glm::length(p));
  return r;
}

void validate(const Glyph& g) {
  const std::size_t n = g.points.size();
  require(n >= 3, "glyph has " + std::to_string(n) + " vertices; a closed polygon needs at least 3");
  require(g.kinds.size() == n, "glyph has " + std::to_string(g.kinds.size()) + " flags for " + std::to_string(n) + " vertices");
  for (std::size_t i = 0; i < n; ++i) {
    require(std::isfinite(g.points[i].x) && std::isfinite(g.points[i].y), "glyph vertex " + std::to_string(i) + " is not finite");
  }
  float extent = 0.f;
  for (glm::vec2 p : g.points) extent = std::max({extent, std::fabs(p.x), std::fabs(p.y)});
  require(std::fabs(signed_area2(g)) > 1e-10f * extent * extent && extent > 0.f, "glyph has zero area");
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share a vertex
      if (segments_intersect(g.points[i], g.points[(i + 1) % n], g.points[j], g.points[(j + 1) % n])) {
        throw std::invalid_argument("glyph is self-intersecting: edge " + std::to_string(i) + " crosses edge " + std::to_string(j));
      }
    }
  }
}

Glyph morph(const Glyph& a, const Glyph& b, float u) {
  require(a.points.size() == b.points.size(), "cannot morph glyphs of " + std::to_string(a.points.size()) + " and " +
                                                  std::to_string(b.points.size()) + " vertices");
  if (u <= 0.f) return a;
  if (u >= 1.f) return b;
  Glyph g;
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    g.points.push_back(a.points[i] + u * (b.points[i] - a.points[i]));
    g.kinds.push_back(a.kinds[i] == VertexKind::Flat || b.kinds[i] == VertexKind::Flat ? VertexKind::Flat : VertexKind::Smooth);
  }
  return g;
}

void validate(const GlyphTransferFunction& tf) {
  require(!tf.stops.empty(), "glyph transfer function has no stops");
  for (std::size_t i = 0; i < tf.stops.size(); ++i) {
    const GlyphStop& s = tf.stops[i];
    const std::string at = "glyph stop " + std::to_string(i);
    require(s.value >= 0.f && s.value <= 1.f, at + ": value " + std::to_string(s.value) + " is outside [0, 1]");
    require(i == 0 || s.value > tf.stops[i - 1].value, at + ": values must increase");
    try {
      validate(s.glyph);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(at + ": " + e.what());
    }
    require(s.glyph.points.size() == tf.stops[0].glyph.points.size(),
            at + " has " + std::to_string(s.glyph.points.size()) + " vertices, stop 0 has " +
                std::to_string(tf.stops[0].glyph.points.size()) + " (morphing needs the same count)");
  }
  require(tf.instant >= 0.f && tf.instant <= 1.f, "instant value must be in [0, 1]");
}

MorphPoint locate(const GlyphTransferFunction& tf, float x) {
  const auto& s = tf.stops;
  const int last = int(s.size()) - 1;
  if (!(x > s.front().value)) return {0, 0.f};  // also NaN
  if (x >= s.back().value) return {last, 0.f};
  int i = 0;
  while (i + 1 < last && x >= s[std::size_t(i) + 1].value) ++i;
  if (tf.mode == MorphMode::Threshold) return {i, 0.f};  // the lower glyph until the next stop
  return {i, (x - s[std::size_t(i)].value) / (s[std::size_t(i) + 1].value - s[std::size_t(i)].value)};
}

Glyph glyph_at(const GlyphTransferFunction& tf, float x) {
  const MorphPoint m = locate(tf, tf.mode == MorphMode::Instant ? tf.instant : x);
  if (m.u == 0.f) return tf.stops[std::size_t(m.lower)].glyph;
  return morph(tf.stops[std::size_t(m.lower)].glyph, tf.stops[std::size_t(m.lower) + 1].glyph, m.u);
}

}  // namespace fc
