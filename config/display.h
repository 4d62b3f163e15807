#pragma once
// The display model as plain data (SGCT-style: configuration is data, validated at the edge).
// Room coordinates are metres, y up, the user facing -z. A screen is a rectangle given by three
// corners; a window (on a node, i.e. an MPI rank, and a GPU) holds channels, each a screen seen
// by one eye in a viewport of the window. A tiled wall is generated from rows, columns, tile
// size, bezels and resolution. Parsing names the JSON path of every error.
#include <algorithm>
#include <utility>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <nlohmann/json_fwd.hpp>

#include "config/input_config.h"
#include "core/render_style.h"
#include "core/scene.h"

namespace fc {

struct Screen {
  std::string name;
  glm::vec3 bottom_left{0.f}, bottom_right{0.f}, top_left{0.f};

  glm::vec3 right() const;   // unit, along the bottom edge
  glm::vec3 up() const;      // unit, along the left edge
  glm::vec3 normal() const;  // unit, towards the viewer (right x up)
  glm::vec3 top_right() const { return bottom_right + (top_left - bottom_left); }
  float width() const;
  float height() const;
};

enum class Eye { Mono, Left, Right };
enum class StereoMode { Mono, QuadBuffer, SideBySide, TopBottom, Anaglyph };
// The stereo modes' names in display files and view settings, one table for both directions.
inline constexpr std::pair<StereoMode, const char*> kStereoModeNames[] = {{StereoMode::Mono, "mono"},
                                                                          {StereoMode::QuadBuffer, "quad"},
                                                                          {StereoMode::SideBySide, "side_by_side"},
                                                                          {StereoMode::TopBottom, "top_bottom"},
                                                                          {StereoMode::Anaglyph, "anaglyph"}};
inline const char* name_of(StereoMode mode) {
  for (const auto& [m, n] : kStereoModeNames)
    if (m == mode) return n;
  return "mono";
}

struct Channel {
  int screen = 0;          // index into Display::screens
  glm::ivec4 viewport{0};  // x, y (from the bottom left), width, height in window pixels
  // Mono, or the one eye this channel shows. With a stereo mode other than Mono, a Mono
  // channel shows both eyes as the mode lays them out.
  Eye eye = Eye::Mono;
};

struct Window {
  std::string name;
  int node = 0;   // MPI rank that drives it
  int gpu = -1;   // EGL device index; -1: the first that works
  glm::ivec2 position{0}, size{1280, 720};
  bool fullscreen = false;
  int monitor = 0;
  std::vector<Channel> channels;
};

struct Stereo {
  StereoMode mode = StereoMode::Mono;
  float eye_separation = 0.064f;  // metres
};

struct HeadPose {
  glm::vec3 position{0.f, 1.7f, 0.f};
  glm::quat orientation{1.f, 0.f, 0.f, 0.f};  // identity: right +x, up +y, looking down -z
};

// How a generated wall was laid out (check-frustum renders it whole and in tiles).
struct WallLayout {
  int rows = 1, columns = 1;
  glm::vec2 tile_size{1.f};          // visible area of one tile, metres
  glm::vec4 bezel{0.f};              // left, right, bottom, top, metres
  glm::ivec2 tile_resolution{1920, 1080};
  glm::vec3 origin{0.f}, right_dir{1.f, 0.f, 0.f}, up_dir{0.f, 1.f, 0.f};
  bool bezel_compensation = true;    // the image skips what the bezels hide
  // Tiles drawn in exact mode (renderer/view.h View::exact): bit for bit their part of the
  // whole wall, at about 1.7 (opaque) to 2 (MBOIT) times the cost on llvmpipe.
  bool exact_tiles = true;
  int first_screen = 0;              // screens[first_screen + row * columns + column]
};

// Where a scene's colour legend goes (RenderStyle::legend): a corner of one screen, or of a
// wall as a whole (kLegendOnWall), which every tile draws its part of.
inline constexpr int kLegendOnWall = -1;
struct LegendPlacement {
  int screen = 0;  // index into Display::screens, or kLegendOnWall
  RenderStyle::Corner corner = RenderStyle::Corner::BottomRight;
};

struct Display {
  std::vector<Screen> screens;
  std::vector<Window> windows;
  Stereo stereo;
  HeadPose head;  // the default head; a tracked pose replaces it per frame
  std::optional<WallLayout> wall;
  InputConfig input;  // devices, tracking, navigation
  // "legend": {"screen": a screen's name or "wall", "corner": "bottom_right" | "bottom_left" |
  // "top_right" | "top_left"}; default: the wall when the display is one, else the screen named
  // "front", else the first screen.
  LegendPlacement legend;
  // The watchdog of a wall over MPI ranks: a rank that has not reached a frame's barrier
  // within frame_timeout seconds ends the job, named (the first frame and frames that bring
  // a new scene wait first_frame_timeout()); renderers wait scene_timeout for the master to
  // build the scene it starts with.
  float frame_timeout = 10.f;
  float scene_timeout = 3600.f;
  float first_frame_timeout() const { return std::max(120.f, 12.f * frame_timeout); }
};

// A wall as one virtual screen (outer bezels included when compensated) of full_size pixels
// at the tiles' pixel density, and where each tile's image sits in it (pixels from the bottom
// left). Only when every offset is a whole number of pixels (always without bezels): tiles
// then render as windows of one image and rasterize exactly as it would.
struct WallPlane {
  Screen screen;
  glm::ivec2 full_size{0};
  std::vector<glm::ivec2> tile_offsets;  // per tile, row-major from the bottom left
};
std::optional<WallPlane> wall_plane(const WallLayout& wall);

// The display with every window (size, position, channel viewports, a wall's tile resolution)
// scaled by `factor` (> 0), for previews and tests at a fraction of the pixels.
Display scaled_display(Display display, float factor);

// The most windows one node (MPI rank, or this process) may drive: each is a render thread
// with a GL context of its own.
inline constexpr int kMaxWindowsPerNode = 64;

// Parses and validates a display file's JSON; throws ConfigError naming the JSON path.
Display parse_display(const nlohmann::json& j);
// Reads, parses and validates; errors name the file too.
Display load_display(const std::string& path);

// Screens of a wall: tile (row, column) with row 0 at the bottom, column 0 at the left.
std::vector<Screen> wall_screens(const WallLayout& wall);
// Checks a screen: corners finite, edges non-degenerate and orthogonal within 1e-3 (cosine).
// Throws ConfigError at `path`.
void validate_screen(const Screen& s, const std::string& path);

// Where an eye is: the head position, offset by half the separation along the head's right.
glm::vec3 eye_position(const HeadPose& head, Eye eye, float separation);

// How close to a screen's plane an eye may come: closer (or behind it: people walk out of
// CAVEs) the eye is moved to this distance in front, so every channel keeps a frustum.
inline constexpr float kMinEyeDistance = 0.01f;  // metres

// The eye's distance in front of the screen's plane (negative behind it).
float eye_distance(const Screen& screen, const glm::vec3& eye);
// The eye, moved along the screen's normal to at least `min_distance` in front of its plane.
glm::vec3 eye_in_front(const Screen& screen, const glm::vec3& eye, float min_distance = kMinEyeDistance);


// The default navigation (room from world): the scene's bounding sphere centred in the box
// around all screens, its radius 0.35 of the box's largest extent, world z up turned to room y
// up.
glm::mat4 fit_scene_to_room(const Bounds& world, const Display& display);

}  // namespace fc
