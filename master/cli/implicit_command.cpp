// flowcave implicit: the implicit flow of a field (implicit-flow-volumes paper §3): every
// sample's backward advection to a termination surface, written as a .vti of f, u, v, t and
// flag, with a one-line summary of where the samples ended.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "config/implicit_spec.h"
#include "gpu/implicit/implicit_flow.h"
#include "master/cli/commands.h"
#include "master/cli/trace_options.h"
#include "gpu/implicit/interval_volume.h"
#include "master/io/implicit_file.h"
#include "master/io/vtk_legacy.h"
#include "master/progress_bar.h"
#include "master/scene_file.h"
#include "master/trace_job.h"
#include "master/inflow_textures.h"
#include "renderer/image.h"

namespace fc {

namespace {
struct ImplicitCommand {
  std::string scene, field = "tornado", field_dims = "64", dims, array, inflow, out = "implicit.vti", write_inflow, surfaces_out, mean;
  float time = 0.f, max_time = -1.f;
  std::vector<float> box;
  bool max_speed = false, quiet = false;
  BackendOptions backend;
};

// "box" (the six faces, ids 0-5) or faces by name ("x-,z+"), numbered in order.
std::vector<TerminationSurface> faces_of(const std::string& text) {
  if (text == "box") {
    std::vector<TerminationSurface> all;
    for (std::uint8_t f = 0; f < 6; ++f) all.push_back(TerminationSurface{SurfaceKind::Face, f, f});
    return all;
  }
  std::vector<TerminationSurface> out;
  std::stringstream in(text);
  for (std::string name; std::getline(in, name, ',');) {
    bool known = false;
    for (std::uint8_t f = 0; f < 6; ++f)
      if (name == kBoxFaceNames[f]) out.push_back(TerminationSurface{SurfaceKind::Face, std::uint8_t(out.size()), f}), known = true;
    if (!known) throw CLI::ValidationError("--inflow", "'" + name + "' is not a face (x-, x+, y-, y+, z-, z+) or box");
  }
  return out;
}
}  // namespace

CommandRun add_implicit_command(CLI::App& app) {
  auto cmd = std::make_shared<ImplicitCommand>();
  CLI::App* sub = app.add_subcommand("implicit", "Compute the implicit flow volume (f, u, v, t per sample, backward to the termination surfaces) and write it as .vti");
  ImplicitCommand& c = *cmd;
  sub->add_option("--scene", c.scene, "a scene file: its data and its \"implicit\" object (the options below win)");
  sub->add_option("--field", c.field, "built-in field (tornado, abc, uniform, rotation, helix) or a field file")->capture_default_str();
  sub->add_option("--field-dims", c.field_dims, "grid size of a built-in field: N or NXxNYxNZ")->capture_default_str();
  sub->add_option("--time", c.time, "tornado time parameter");
  sub->add_option("--array", c.array, "point array to read from a field file (default: the vectors)");
  sub->add_option("--dims", c.dims, "the sample grid: N or NXxNYxNZ (default: the scene's, else the field's own grid)");
  sub->add_option("--box", c.box, "the sample grid's box: x0 y0 z0 x1 y1 z1 (default: the field's)")->expected(6);
  sub->add_option("--inflow", c.inflow, "termination faces: box (all six, ids 0-5) or a list such as x-,z+ (default: the scene's surfaces, else box)");
  sub->add_option("--max-time", c.max_time, "advection time limit (0: four box diagonals at the field's mean speed)");
  sub->add_flag("--max-speed", c.max_speed, "also store the maximum speed along each path (array max_speed)");
  sub->add_option("--mean", c.mean,
                  "also store the time-weighted mean along each path (array mean_NAME) of velocity_magnitude, vorticity_magnitude, "
                  "normalized_helicity or a one-component point array of the field file");
  add_backend_options(*sub, c.backend);
  sub->add_option("-o,--out", c.out, "output file (.vti)")->capture_default_str();
  sub->add_option("--write-inflow", c.write_inflow, "also write each surface's inflow texture, painted, as DIR/inflow_ID.png (v up)");
  sub->add_option("--surfaces-out", c.surfaces_out, "also extract the scene's interval stream surfaces and time surfaces (\"interval\") and write them as one VTK mesh");
  sub->add_flag("-q,--quiet", c.quiet, "no progress bar");
  return [cmd, sub]() -> int {
    if (!sub->parsed()) return -1;
    ImplicitCommand& c = *cmd;
    SceneSpec spec;
    if (!c.scene.empty()) spec = read_scene_file(c.scene);
    FieldSource field = field_source(spec.data);
    if (c.scene.empty() || sub->count("--field")) field.name_or_path = c.field;
    if (c.scene.empty() || sub->count("--field-dims")) field.dims = parse_dims(c.field_dims, "--field-dims");
    if (sub->count("--time")) field.time = c.time;
    if (sub->count("--array")) field.read.array = c.array;
    ImplicitParams params = spec.implicit.value_or(ImplicitParams{});
    if (!c.dims.empty()) params.dims = parse_dims(c.dims, "--dims");
    if (!c.box.empty()) {
      if (c.dims.empty() && params.dims == glm::ivec3(0)) throw CLI::ValidationError("--box", "a sample grid's box needs its --dims");
      params.box = std::array<float, 6>{c.box[0], c.box[1], c.box[2], c.box[3], c.box[4], c.box[5]};
    }
    if (!c.inflow.empty()) params.surfaces = faces_of(c.inflow);
    if (params.surfaces.empty()) params.surfaces = faces_of("box");
    if (sub->count("--max-time")) {
      if (!(c.max_time >= 0.f)) throw CLI::ValidationError("--max-time", "must not be negative (0: the default)");
      params.max_time = c.max_time;
    }
    params.max_speed = params.max_speed || c.max_speed;
    if (!c.mean.empty()) params.mean = c.mean;

    if (!c.write_inflow.empty()) {
      std::filesystem::create_directories(c.write_inflow);
      const std::vector<SurfaceInflow> textures = inflow_textures(params);
      for (std::size_t k = 0; k < textures.size(); ++k) {
        const InflowSpec& spec = params.inflow[k];
        const InflowTexture& t = textures[k].texture;
        Image image{t.width, t.height, std::vector<glm::vec4>(t.texels.size()), {}};
        for (int j = 0; j < t.height; ++j)
          for (int i = 0; i < t.width; ++i) image.pixels[std::size_t(t.height - 1 - j) * std::size_t(t.width) + std::size_t(i)] = t.at(i, j);
        const std::filesystem::path path = std::filesystem::path(c.write_inflow) / ("inflow_" + std::to_string(spec.surface) + ".png");
        write_png(path, image);
        std::printf("wrote %s (%dx%d, %zu strokes)\n", path.c_str(), t.width, t.height, spec.strokes.size());
      }
    }
    const VectorField f = load_field(field);
    const std::vector<float> mean_of = [&] {
      try {
        return load_mean_scalar(field, params.mean);
      } catch (const std::exception& e) {
        throw CLI::ValidationError("--mean", e.what());
      }
    }();
    const Backend backend = open_backend(c.backend);
    const SampleGrid grid = implicit_grid(f, params);
    ProgressBar bar("implicit flow of " + std::to_string(grid.dims.x) + "x" + std::to_string(grid.dims.y) + "x" + std::to_string(grid.dims.z) + " samples", !c.quiet);
    const auto t0 = std::chrono::steady_clock::now();
    const ImplicitVolume vol = compute_implicit_flow(f, params, backend, [&](std::int64_t d, std::int64_t t) { bar.update(d, t); }, mean_of);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    bar.finish();
    write_implicit_vti(c.out, vol);

    if (!c.surfaces_out.empty()) {
      if (!params.interval) throw CLI::ValidationError("--surfaces-out", "the scene has no \"interval\" to extract surfaces of (config/implicit_spec.h)");
      const std::vector<SurfaceInflow> textures = inflow_textures(params);
      const ImplicitSurfaces made = implicit_surfaces(vol, params, inflow_of(textures, params.interval->phi.surface));
      std::size_t triangles = 0;
      for (const Mesh& m : made.meshes) triangles += m.triangle_count();
      write_vtk_mesh(c.surfaces_out, merged_meshes(made.meshes), VtkEncoding::Binary);
      std::printf("wrote %s: %zu surfaces, %zu triangles; the interval volume is %.4g\n", c.surfaces_out.c_str(), made.meshes.size(), triangles, made.interval_volume);
    }
    std::size_t flags[kImplicitFlagCount] = {};
    for (std::uint8_t x : vol.flag) ++flags[x < kImplicitFlagCount ? x : 0];
    const double n = double(vol.samples());
    std::printf("implicit flow of %zu samples in %.2f s (%.0f samples/s, %u threads, time limit %.3g):", vol.samples(), seconds, n / seconds,
                backend.threads(), double(resolve_implicit(f, params).max_time));
    const char* separator = " ";
    for (int k = 0; k < kImplicitFlagCount; ++k)
      if (flags[k]) std::printf("%s%s %.1f %%", separator, implicit_flag_name(ImplicitFlag(k)), 100.0 * double(flags[k]) / n), separator = ", ";
    std::printf("; wrote %s\n", c.out.c_str());
    return 0;
  };
}

}  // namespace fc
