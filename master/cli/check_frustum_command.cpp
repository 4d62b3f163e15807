// flowcave check-frustum: renders a tiled wall whole and tile by tile, stitches the tiles and
// compares (renderer/frustum_split.h); prints one JSON line and exits 1 when they differ by
// more than 1/255 in any channel.
#include <cstdio>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "master/cli/commands.h"
#include "master/cli/scene_source.h"
#include "master/cli/size_option.h"
#include "renderer/channel_frustum.h"
#include "renderer/frustum_split.h"
#include "renderer/gl/headless_context.h"

namespace fc {

namespace {
struct CheckFrustumCommand {
  std::string display;
  SceneSource source;
  std::string tile_resolution;  // "WxH": override the display's
  bool no_guard_band = false;
  std::string out;
  int device = -1;
};
}  // namespace

CommandRun add_check_frustum_command(CLI::App& app) {
  auto cmd = std::make_shared<CheckFrustumCommand>();
  CLI::App* sub = app.add_subcommand("check-frustum", "Render a tiled wall whole and tile by tile and compare (frustum-split consistency)");
  sub->add_option("--display", cmd->display, "display file with a \"wall\"")->required();
  add_scene_source_options(*sub, cmd->source);
  sub->add_option("--tile-resolution", cmd->tile_resolution, "tile size in pixels, WxH (default: the display's)");
  sub->add_flag("--no-guard-band", cmd->no_guard_band, "render tiles without the guard band (shows what it is for: outlines then differ)");
  sub->add_option("--out", cmd->out, "also write whole.png, stitched.png and diff.png here");
  sub->add_option("--device", cmd->device, "EGL device index (-1: the first that works)")->capture_default_str();
  return [cmd, sub]() -> int {
    if (!sub->parsed()) return -1;
    CheckFrustumCommand& c = *cmd;
    const Display display = load_display(c.display);
    if (!display.wall) throw std::runtime_error(c.display + ": check-frustum needs a display with a \"wall\"");
    Display wall_display = display;
    WallLayout& wall = *wall_display.wall;
    if (!c.tile_resolution.empty()) {
      const glm::ivec2 size = parse_size_option(c.tile_resolution, "--tile-resolution", 1, 16384);
      wall.tile_resolution = size;
      for (int i = 0; i < wall.rows * wall.columns && i < int(wall_display.windows.size()); ++i) {
        wall_display.windows[std::size_t(i)].size = size;
        for (Channel& ch : wall_display.windows[std::size_t(i)].channels) ch.viewport = {0, 0, size.x, size.y};
      }
    }
    const Backend backend = open_backend(c.source.mesh.trace.backend);
    const BuiltScene built = build_scene(c.source, backend);
    const auto context = HeadlessContext::create(c.device);
    Renderer renderer;
    renderer.set_scene(built.scene);
    const SplitComparison r = compare_wall_split(renderer, wall_display, display.head, fit_scene_to_room(built.bounds, display), built.bounds,
                                                 View(built.style), !c.no_guard_band);
    if (!c.out.empty()) {
      std::filesystem::create_directories(c.out);
      write_png(std::filesystem::path(c.out) / "whole.png", r.whole);
      write_png(std::filesystem::path(c.out) / "stitched.png", r.stitched);
      Image diff = r.whole;
      for (std::size_t i = 0; i < diff.pixels.size(); ++i) diff.pixels[i] = glm::vec4(glm::vec3(glm::abs(r.whole.pixels[i] - r.stitched.pixels[i])) * 50.f, 1.f);
      write_png(std::filesystem::path(c.out) / "diff.png", diff);
    }
    // The mismatched pixels (at most 8), whole against stitched, for finding the cause.
    nlohmann::json mismatches = nlohmann::json::array();
    for (std::size_t i = 0; i < r.whole.pixels.size() && mismatches.size() < 8; ++i) {
      const glm::vec4 a = r.whole.pixels[i], b = r.stitched.pixels[i], d = glm::abs(a - b);
      if (std::max(std::max(d.r, d.g), std::max(d.b, d.a)) <= 1.f / 255.f) continue;
      mismatches.push_back({{"x", i % std::size_t(r.width)}, {"y", i / std::size_t(r.width)}, {"whole", {a.r, a.g, a.b, a.a}}, {"stitched", {b.r, b.g, b.b, b.a}}});
    }
    const char* modes[] = {"opaque", "blended", "mboit", "exact"};
    std::printf("%s\n", nlohmann::json{{"check", "frustum_split"}, {"display", c.display}, {"tiles", r.tiles}, {"width", r.width},
                                       {"height", r.height}, {"transparency", modes[int(built.style.transparency)]},
                                       {"outlines", built.style.outlines}, {"guard_band", c.no_guard_band ? 0 : built.style.guard_band},
                                       {"max_abs_diff", r.max_abs_diff}, {"mismatched_pixels", r.mismatched_pixels},
                                       {"worst_pixel", {r.worst_pixel.x, r.worst_pixel.y}}, {"mismatches", mismatches}, {"passes", r.passes}}
                            .dump()
                            .c_str());
    return r.passes ? 0 : 1;
  };
}

}  // namespace fc
