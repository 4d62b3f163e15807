// Every scene shipped in config/scenes builds and renders headless, with its legend, into an
// image that shows something: not one colour, and not all one hue (a transfer function whose
// range missed the data paints every line alike).
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "master/built_scene.h"
#include "master/scene_file.h"
#include "renderer/renderer.h"
#include "tests/renderer/gl_test_context.h"
#include "tests/test_paths.h"

namespace fc {
namespace {

// The share of the pixels in each of twelve hue sectors, among pixels with some colour in them.
std::array<float, 12> hue_shares(const Image& img) {
  std::array<float, 12> share{};
  for (const glm::vec4& p : img.pixels) {
    const float hi = std::max({p.r, p.g, p.b}), lo = std::min({p.r, p.g, p.b});
    if (hi < 0.03f || (hi - lo) / hi < 0.25f) continue;  // dark or grey: no hue
    float h = hi == p.r ? (p.g - p.b) / (hi - lo) : hi == p.g ? 2.f + (p.b - p.r) / (hi - lo) : 4.f + (p.r - p.g) / (hi - lo);
    h = std::fmod(h + 6.f, 6.f);
    share[std::min(std::size_t(h * 2.f), std::size_t(11))] += 1.f / float(img.pixels.size());
  }
  return share;
}

TEST(ShippedScenes, EveryOneRendersSomethingColourful) {
  FC_REQUIRE_GL();
  const std::filesystem::path dir = test::data_file("..") / ".." / "config" / "scenes";
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 10u);
  const Backend backend = Backend::cpu(0);
  Renderer r;
  for (const std::filesystem::path& f : files) {
    SCOPED_TRACE(f.filename().string());
    SceneSpec spec = read_scene_file(f);
    spec.render.legend = true;
    const BuiltScene built = build_scene(spec, "none", backend);
    r.set_scene(built.scene);
    View v(built.style);
    const View framed = framing_view(built.bounds, 240, 135);
    v.width = framed.width, v.height = framed.height, v.eye = framed.eye, v.view = framed.view, v.projection = framed.projection;
    const Image img = r.render(v);
    int differing = 0;
    for (const glm::vec4& p : img.pixels) differing += glm::length(glm::vec3(p - img.pixels[0])) > 0.05f;
    EXPECT_GT(differing, int(img.pixels.size() / 50)) << "nearly one colour";
    const std::array<float, 12> share = hue_shares(img);
    const auto hues = std::count_if(share.begin(), share.end(), [](float s) { return s > 0.004f; });
    EXPECT_GE(hues, 2) << "all one hue";
  }
}

}  // namespace
}  // namespace fc
