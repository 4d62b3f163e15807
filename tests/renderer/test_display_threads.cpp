// One render thread per window, all swapping together: every window shows the same frame,
// phase and scene version at every swap; the threads draw exactly what one thread would; a
// new scene version reaches every window before the frame that uses it.
#include <gtest/gtest.h>

#include "renderer/display_threads.h"
#include "tests/renderer/gl_test_context.h"
#include "tests/renderer/render_fixtures.h"
#include "tests/test_paths.h"

namespace fc {
namespace {
using namespace fc::test;

TEST(DisplayThreads, EveryWindowSwapsTheSameFrameAndMatchesOneThread) {
  FC_REQUIRE_GL();
  const Display cave = scaled_display(load_display((std::filesystem::path(FC_TEST_DATA_DIR) / "../../config/displays/cave4.json").string()),
                                      1.f / 16.f);
  ASSERT_EQ(cave.windows[0].size, glm::ivec2(64, 64));
  Mesh lit = straight_tube(1.f, make_circle(12), 0.3f), dark = lit;
  for (float& v : dark.ring_value) v = 0.f;
  auto v1 = std::make_shared<const Scene>(single_surface_scene(lit, grey(), {}, 1));
  auto v2 = std::make_shared<const Scene>(single_surface_scene(dark, grey(), {}, 2));
  View style;
  const std::vector<int> windows{0, 1, 2, 3};
  std::vector<std::vector<WindowFrame>> frames;
  std::vector<FrameState> states;
  {
    DisplayThreads threads(cave, windows, style);
    for (std::uint64_t f = 0; f < 3; ++f) {
      FrameState s;
      s.frame = f;
      s.phase = 0.25f * float(f);
      s.head_position = cave.head.position + glm::vec3(0.1f * float(f), 0.f, 0.f);  // the head moves every frame
      s.room_from_world = fit_scene_to_room(bounds_of(lit), cave);
      threads.draw_frame(s, f < 2 ? v1 : v2);
      frames.push_back(threads.last_frames());
      states.push_back(s);
    }
    const std::vector<SwapRecord> swaps = threads.swaps();
    ASSERT_EQ(swaps.size(), 12u);
    for (std::size_t i = 0; i < swaps.size(); ++i) {
      const std::uint64_t f = i / 4;  // all four swaps of a frame come before any of the next
      EXPECT_EQ(swaps[i].frame, f);
      EXPECT_EQ(swaps[i].phase, 0.25f * float(f));
      EXPECT_EQ(swaps[i].scene_version, f < 2 ? 1u : 2u);
    }
  }
  // The same frames drawn by one thread, window after window.
  Renderer one;
  for (std::size_t f = 0; f < 3; ++f) {
    one.set_scene(f < 2 ? v1 : v2);
    const HeadPose head{states[f].head_position, states[f].head_orientation};
    for (int w : windows) {
      const WindowFrame expect = render_window(one, cave, w, head, states[f].room_from_world, bounds_of(lit), style);
      EXPECT_EQ(frames[f][std::size_t(w)].image.pixels, expect.image.pixels) << "frame " << f << " window " << w;
      EXPECT_EQ(frames[f][std::size_t(w)].right.pixels, expect.right.pixels) << "frame " << f << " window " << w;
    }
  }
  // The head moved: frames differ; the darker scene version shows from frame 2 on.
  EXPECT_NE(frames[0][0].image.pixels, frames[1][0].image.pixels);
  float bright1 = 0, bright2 = 0;
  for (const glm::vec4& p : frames[1][0].image.pixels) bright1 += p.r;
  for (const glm::vec4& p : frames[2][0].image.pixels) bright2 += p.r;
  EXPECT_LT(bright2, bright1);
}

// A window whose context cannot be made (a GPU that is not there) is reported by the first
// frame, naming the reason, and the threads end cleanly: no std::terminate, no hang.
TEST(DisplayThreads, AFramesStereoPreviewAndEyeSeparationReachEveryWindow) {
  FC_REQUIRE_GL();
  const Display desktop = scaled_display(load_display((std::filesystem::path(FC_TEST_DATA_DIR) / "../../config/displays/desktop.json").string()), 0.1f);
  ASSERT_EQ(desktop.stereo.mode, StereoMode::Mono);
  Mesh lit = straight_tube(1.f, make_circle(12), 0.3f);
  auto scene = std::make_shared<const Scene>(single_surface_scene(lit, grey(), {}, 1));
  DisplayThreads threads(desktop, {0}, View{});
  FrameState s;
  s.room_from_world = fit_scene_to_room(bounds_of(lit), desktop);
  threads.draw_frame(s, scene);
  EXPECT_EQ(threads.last_frames()[0].eye_images.size(), 1u);  // the display's mono
  s.stereo_mode = std::int32_t(StereoMode::SideBySide);
  s.eye_separation = 0.1f;
  threads.draw_frame(s, scene);
  const std::vector<Image> eyes = threads.last_frames()[0].eye_images;
  ASSERT_EQ(eyes.size(), 2u);  // previewed side by side: a left and a right eye
  EXPECT_NE(eyes[0].pixels, eyes[1].pixels);  // 10 cm apart, they differ
  s.stereo_mode = -1;
  threads.draw_frame(s, scene);
  EXPECT_EQ(threads.last_frames()[0].eye_images.size(), 1u);  // back to the display's own
}

TEST(DisplayThreads, AContextThatCannotBeMadeIsReportedAndTheThreadsJoin) {
  FC_REQUIRE_GL();
  Display cave = scaled_display(load_display((std::filesystem::path(FC_TEST_DATA_DIR) / "../../config/displays/cave4.json").string()), 1.f / 16.f);
  cave.windows[2].gpu = 63;
  auto scene = std::make_shared<const Scene>(single_surface_scene(straight_tube(1.f, make_circle(8), 0.3f), grey(), {}, 1));
  for (int attempt = 0; attempt < 2; ++attempt) {  // twice: nothing is left behind
    DisplayThreads threads(cave, {0, 1, 2, 3}, View{});
    FrameState s;
    s.room_from_world = fit_scene_to_room(bounds_of(scene->surfaces[0].mesh), cave);
    try {
      threads.draw_frame(s, scene);
      FAIL() << "a window on a missing GPU drew";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("no EGL device 63"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace fc
