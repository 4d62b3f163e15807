// flowcave render: the scene rendered headless (EGL) and written as PNG and OpenEXR.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "master/cli/commands.h"
#include "master/cli/mesh_source.h"
#include "renderer/gl/headless_context.h"
#include "renderer/mesh_renderer.h"

namespace fc {

namespace {
struct RenderCommand {
  MeshSource source;
  std::string out = "out";
  int width = 1280, height = 720;
  std::string colormap = "viridis";
  int device = -1;
};
}  // namespace

CommandRun add_render_command(CLI::App& app) {
  auto cmd = std::make_shared<RenderCommand>();
  CLI::App* sub = app.add_subcommand("render", "Render the scene headless (EGL) to PNG and OpenEXR images");
  add_mesh_source_options(*sub, cmd->source);
  sub->add_option("--out", cmd->out, "output folder (frame_0000.png and .exr)")->capture_default_str();
  sub->add_option("--width", cmd->width, "image width")->capture_default_str()->check(CLI::Range(1, 16384));
  sub->add_option("--height", cmd->height, "image height")->capture_default_str()->check(CLI::Range(1, 16384));
  sub->add_option("--colormap", cmd->colormap, "transfer function: viridis, magma, coolwarm or grey")->capture_default_str();
  sub->add_option("--device", cmd->device, "EGL device index (-1: the first that works)")->capture_default_str();
  return [cmd, sub]() -> int {
    if (!sub->parsed()) return -1;
    RenderCommand& c = *cmd;
    const Backend backend = Backend::cpu(c.source.trace.threads);
    const BuiltMesh b = build_mesh(c.source, backend);
    const auto context = HeadlessContext::create(c.device);
    std::fprintf(stderr, "flowcave: rendering headless on %s (%s, %s)\n", context->info().renderer.c_str(),
                 context->info().version.c_str(), context->info().platform.c_str());
    MeshRenderer renderer(b.mesh);
    View view = framing_view(b.mesh, c.width, c.height);
    view.colormap = c.colormap;
    const auto t0 = std::chrono::steady_clock::now();
    const Image image = renderer.render(view);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::filesystem::create_directories(c.out);
    const std::filesystem::path png = std::filesystem::path(c.out) / "frame_0000.png";
    const std::filesystem::path exr = std::filesystem::path(c.out) / "frame_0000.exr";
    write_png(png, image);
    write_exr(exr, image);
    std::printf("rendered %zu triangles at %dx%d in %.1f ms; wrote %s and %s\n", b.mesh.triangle_count(), c.width, c.height, ms,
                png.c_str(), exr.c_str());
    return 0;
  };
}

}  // namespace fc
