#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "config/display.h"
#include "master/input/input_recording.h"
#include "master/io/input_error.h"
#include "master/session/control_port.h"
#include "master/session/edit_script.h"
#include "master/session/session.h"
#include "tests/test_paths.h"

namespace fc {
namespace {

const std::string kDesktop = std::string(FC_TEST_DATA_DIR) + "/../../config/displays/desktop.json";

// The tornado, small: 60 lines in a 16^3 grid.
SessionOptions small_tornado() {
  SessionOptions o;
  o.spec = scene_spec_from_json(nlohmann::json::parse(R"({"data": {"dims": 16}, "seeding": {"count": 60},
                                                          "tracing": {"max_steps": 60, "direction": "both"},
                                                          "extrusion": {"radius": 0.01}})"));
  o.cache = "none";
  o.backend = {BackendChoice::Cpu, 1};
  o.frames = 1000;
  o.quiet = true;
  return o;
}

// Frames until the session draws what the worker rebuilt (a rebuild of these lines takes
// milliseconds); the frame that drew it.
SessionFrame frame_after_rebuild(Session& s) {
  s.wait_for_rebuild();
  return s.next_frame();
}

TEST(Session, ARenderOnlyEditIsANewStyleInTheNextFrameWithoutARebuild) {
  const Display display = load_display(kDesktop);
  LocalTransport transport;
  Session s(small_tornado(), display, transport);
  const SessionFrame first = s.next_frame();
  EXPECT_EQ(first.state.scene_version, 1u);
  EXPECT_EQ(first.state.style_version, 1u);
  const ScenePipeline::Runs runs = s.runs();
  const EditOutcome o = s.edit(nlohmann::json::parse(R"({"render": {"colormap": "magma", "background": [1, 1, 1, 1], "outlines": true}})"));
  EXPECT_EQ(o.status, EditOutcome::Status::Applied);
  EXPECT_TRUE(o.changed);
  EXPECT_FALSE(o.rebuild);
  EXPECT_EQ(o.style_version, 2u);
  const SessionFrame next = s.next_frame();
  EXPECT_TRUE(next.new_style);
  EXPECT_FALSE(next.new_scene);
  EXPECT_EQ(next.scene, first.scene);  // the same geometry, not even copied
  EXPECT_EQ(next.state.style_version, 2u);
  EXPECT_EQ(next.style->surfaces[0].colormap, "magma");
  EXPECT_EQ(next.style->view.background, glm::vec4(1.f));
  EXPECT_TRUE(next.style->view.outlines);
  EXPECT_EQ(next.style->view.guard_band, 2);  // follows the outlines
  EXPECT_FALSE(s.rebuilding());
  EXPECT_EQ(s.runs().lines, runs.lines);
  EXPECT_EQ(s.runs().meshes, runs.meshes);
  // An edit that changes nothing is applied and changes no version.
  const EditOutcome same = s.edit(nlohmann::json::parse(R"({"render": {"colormap": "magma"}})"));
  EXPECT_EQ(same.status, EditOutcome::Status::Applied);
  EXPECT_FALSE(same.changed);
  EXPECT_FALSE(s.next_frame().new_style);
  // The colour range and the legend are the look too: a fixed range is a window over the
  // scene's normalized values, from the range the scene carries; a bad one is refused, named.
  const ValueRange& speeds = first.scene->color_range;
  ASSERT_EQ(speeds.attribute, "velocity_magnitude");
  const float lo = speeds.min + 0.25f * (speeds.max - speeds.min), hi = speeds.min + 0.75f * (speeds.max - speeds.min);
  const EditOutcome fixed = s.edit(nlohmann::json{{"render", {{"range", {lo, hi}}, {"legend", true}}}});
  EXPECT_FALSE(fixed.rebuild);
  const SessionFrame windowed = s.next_frame();
  EXPECT_TRUE(windowed.new_style);
  EXPECT_EQ(windowed.scene, first.scene);
  EXPECT_NEAR(windowed.style->surfaces[0].value_window.x, 0.25f, 1e-5f);
  EXPECT_NEAR(windowed.style->surfaces[0].value_window.y, 0.75f, 1e-5f);
  EXPECT_TRUE(windowed.style->view.legend);
  const EditOutcome bad = s.edit(nlohmann::json::parse(R"({"render": {"range": [1, 0]}})"));
  EXPECT_EQ(bad.status, EditOutcome::Status::Refused);
  EXPECT_EQ(bad.path, "/render/range") << bad.error;
}

TEST(Session, RefusedEditsNameTheirPathAndChangeNothing) {
  const Display display = load_display(kDesktop);
  LocalTransport transport;
  Session s(small_tornado(), display, transport);
  s.next_frame();
  const SceneSpec before = s.spec();
  for (const auto& [patch, path] : std::vector<std::pair<std::string, std::string>>{
           {R"({"render": {"colormap": "jet"}})", "/render/colormap"},
           {R"({"render": {"moments": 5}})", "/render/moments"},
           {R"({"filters": ["length=3"]})", "/filters/0"},
           {R"({"seeding": {"count": -1}})", "/seeding/count"},
           {R"({"extrusion": {"radius": "wide"}})", "/extrusion/radius"},
           {R"({"extrusion": {"glyphs": {"stops": []}}})", "/extrusion/glyphs/stops"},
           {R"({"tornado": true})", "/tornado"},
           {R"({"seeding": {"placement": "line", "rake": null}})", "/seeding/rake"},
           {R"([1, 2])", "/"}}) {
    SCOPED_TRACE(patch);
    const EditOutcome o = s.edit(nlohmann::json::parse(patch));
    EXPECT_EQ(o.status, EditOutcome::Status::Refused);
    EXPECT_EQ(o.path, path) << o.error;
    EXPECT_FALSE(o.error.empty());
    const nlohmann::json reply = o.to_json();
    EXPECT_EQ(reply["status"], "refused");
    EXPECT_EQ(reply["path"], path);
  }
  EXPECT_EQ(s.spec(), before);
  const SessionFrame f = s.next_frame();
  EXPECT_FALSE(f.new_style);
  EXPECT_FALSE(f.new_scene);
  EXPECT_EQ(f.state.style_version, 1u);
  EXPECT_FALSE(s.rebuilding());
}

TEST(Session, AFilterEditRebuildsWithoutTracingAndEveryFrameMeanwhileDrawsTheOldScene) {
  const Display display = load_display(kDesktop);
  LocalTransport transport;
  Session s(small_tornado(), display, transport);
  const SessionFrame first = s.next_frame();
  const std::size_t rings = first.scene->surfaces[0].mesh.ring_count();
  const ScenePipeline::Runs before = s.runs();
  const EditOutcome o = s.edit(nlohmann::json::parse(R"({"filters": ["length>=1.5"]})"));
  EXPECT_EQ(o.status, EditOutcome::Status::Applied);
  EXPECT_TRUE(o.rebuild);
  const SessionFrame f = frame_after_rebuild(s);
  EXPECT_TRUE(f.new_scene);
  EXPECT_EQ(f.state.scene_version, 2u);
  EXPECT_LT(f.scene->surfaces[0].mesh.ring_count(), rings);
  EXPECT_EQ(s.runs().lines, before.lines);  // not traced again
  EXPECT_EQ(s.runs().filters, before.filters + 1);
  EXPECT_EQ(s.runs().meshes, before.meshes + 1);
  // A glyph edit: extrusion again, no filtering.
  s.edit(nlohmann::json::parse(R"({"extrusion": {"radius": 0.02, "glyphs": {"stops": [{"value": 0, "glyph": {"shape": "star", "vertices": 8}}]}}})"));
  const SessionFrame g = frame_after_rebuild(s);
  EXPECT_EQ(g.state.scene_version, 3u);
  EXPECT_EQ(s.runs().filters, before.filters + 1);
  EXPECT_EQ(s.runs().meshes, before.meshes + 2);
  EXPECT_EQ(s.runs().lines, before.lines);
  // Re-seeding traces again.
  s.edit(nlohmann::json::parse(R"({"seeding": {"count": 30, "random_seed": 9}})"));
  frame_after_rebuild(s);
  EXPECT_EQ(s.runs().lines, before.lines + 1);
}

TEST(Session, ANewerGeometryEditSupersedesTheOneInFlight) {
  const Display display = load_display(kDesktop);
  LocalTransport transport;
  Session s(small_tornado(), display, transport);
  s.next_frame();
  for (int i = 1; i <= 5; ++i) s.edit(nlohmann::json{{"extrusion", {{"radius", 0.01 + 0.002 * i}}}});
  const SessionFrame f = frame_after_rebuild(s);
  EXPECT_TRUE(f.new_scene);
  EXPECT_EQ(s.spec().extrusion.params.radius, 0.02f);
  // What is drawn is the last edit's scene: a fresh session started with that spec builds the same.
  SessionOptions fresh = small_tornado();
  fresh.spec = s.spec();
  Session t(std::move(fresh), display, transport);
  EXPECT_EQ(t.next_frame().scene->surfaces, f.scene->surfaces);
}

TEST(Session, AnEditBackToTheBuiltGeometryCancelsTheRebuild) {
  const Display display = load_display(kDesktop);
  LocalTransport transport;
  Session s(small_tornado(), display, transport);
  const std::uint64_t version = s.next_frame().scene->version;
  ASSERT_TRUE(s.line_attributes());  // the first build traced: the console's histograms
  const auto length = std::find_if(s.line_attributes()->begin(), s.line_attributes()->end(), [](const Attribute& a) { return a.name == "length"; });
  ASSERT_NE(length, s.line_attributes()->end());
  EXPECT_EQ(length->values.size(), 60u);  // one per traced line, before any filter
  const SceneSpec built = s.built_spec();
  EXPECT_TRUE(s.edit(nlohmann::json{{"seeding", {{"count", 90}}}}).rebuild);
  // The console's cancel: the patch that takes the spec back to what is drawn.
  const EditOutcome back = s.edit(spec_patch(s.spec(), built));
  EXPECT_EQ(back.status, EditOutcome::Status::Applied);
  EXPECT_FALSE(back.rebuild);
  EXPECT_EQ(s.spec(), built);
  s.wait_for_rebuild();
  for (int i = 0; i < 3; ++i) EXPECT_EQ(s.next_frame().scene->version, version);  // the cancelled build is never shown
  EXPECT_FALSE(s.rebuilding());
}

// With wait_for_rebuilds a geometry edit is drawn on the frame it is applied, however long its
// rebuild takes (here a reseed that traces again); without, the rebuild may land frames later.
TEST(Session, WaitingForRebuildsDrawsAnEditOnItsOwnFrame) {
  const Display display = load_display(kDesktop);
  LocalTransport transport;
  SessionOptions o = small_tornado();
  o.wait_for_rebuilds = true;
  Session s(std::move(o), display, transport);
  const std::uint64_t version = s.next_frame().scene->version;
  for (int edit = 1; edit <= 3; ++edit) {
    EXPECT_TRUE(s.edit(nlohmann::json{{"seeding", {{"count", 60 + 20 * edit}}}}).rebuild);
    const SessionFrame f = s.next_frame();
    EXPECT_EQ(f.scene->version, version + std::uint64_t(edit)) << "edit " << edit;
    EXPECT_EQ(f.state.scene_version, f.scene->version);
    EXPECT_FALSE(s.rebuilding());
  }
}

TEST(Session, TheWandWorksTheConsolePanelInsteadOfNavigatingWhenItIsOnIt) {
  const Display display = load_display(kDesktop);
  LocalTransport transport;
  auto grab_and_move = [&](bool on_console) {
    Session s(small_tornado(), display, transport);
    SessionInput in;
    SimulatedWand w;
    w.pose.position = {0.f, 1.2f, -0.3f};
    w.buttons = 1u << DTrackConfig{}.grab_button;
    in.wand = w;
    in.wand_on_console = on_console;
    const glm::mat4 before = s.next_frame(in).state.room_from_world;
    EXPECT_TRUE(s.wand());
    EXPECT_EQ(s.wand()->buttons, w.buttons);  // the console sees the buttons either way
    EXPECT_EQ(s.wand()->pose.position, w.pose.position);
    for (int i = 1; i <= 3; ++i) {
      in.wand->pose.position.x += 0.1f;
      s.next_frame(in);
    }
    return std::make_pair(before, s.next_frame(in).state.room_from_world);
  };
  const auto [grabbed_before, grabbed_after] = grab_and_move(false);
  EXPECT_NE(grabbed_before, grabbed_after);  // grabbing the world drags it along
  const auto [console_before, console_after] = grab_and_move(true);
  EXPECT_EQ(console_before, console_after);  // on the console, the grab button is the console's
}

// Played back without a console, the wand's grab on the panel still does not move the world.
TEST(Session, TheWandOnTheConsoleIsRecordedAndPlayedBack) {
  const Display display = load_display(kDesktop);
  LocalTransport transport;
  const std::string recording = std::string(FC_TEST_SCRATCH_DIR) + "/wand_on_console.jsonl";
  std::vector<glm::mat4> live;
  {
    SessionOptions o = small_tornado();
    o.frames = 8;
    o.timestep = 1.0 / 60.0;
    o.input.record = recording;
    Session s(std::move(o), display, transport);
    SessionInput in;
    SimulatedWand w;
    w.pose.position = {0.f, 1.2f, -0.3f};
    w.buttons = 1u << DTrackConfig{}.grab_button;
    in.wand = w;
    for (int frame = 0; frame < 8; ++frame) {
      in.wand_on_console = frame < 4;  // on the panel, then off it, still grabbing
      in.wand->pose.position.x += 0.1f;
      live.push_back(s.next_frame(in).state.room_from_world);
    }
  }
  EXPECT_EQ(live[0], live[3]);  // on the panel: the world stays
  EXPECT_NE(live[4], live[7]);  // off it: the grab drags the world
  SessionOptions o = small_tornado();
  o.frames.reset();
  o.timestep = 1.0 / 60.0;
  o.input.playback = recording;
  Session s(std::move(o), display, transport);
  std::vector<glm::mat4> played;
  for (SessionFrame f = s.next_frame(); !f.stop; f = s.next_frame()) played.push_back(f.state.room_from_world);
  EXPECT_EQ(played, live);
}

TEST(Session, ViewSettingsReachEveryFrameAndAreRecordedAndPlayedBack) {
  const Display display = load_display(kDesktop);
  LocalTransport transport;
  const std::string recording = std::string(FC_TEST_SCRATCH_DIR) + "/view_settings.jsonl";
  {
    SessionOptions o = small_tornado();
    o.frames = 6;
    o.input.record = recording;
    o.timestep = 1.0 / 60.0;
    Session s(std::move(o), display, transport);
    EXPECT_EQ(s.next_frame().state.stereo_mode, -1);
    const EditOutcome bad = s.set_view({{"stereo", "holographic"}});
    EXPECT_EQ(bad.status, EditOutcome::Status::Refused);
    EXPECT_EQ(bad.path, "/stereo");
    EXPECT_EQ(s.set_view({{"eye_separation", 0.5}}).path, "/eye_separation");
    EXPECT_EQ(s.set_view({{"focus", 1}}).path, "/focus");
    EXPECT_EQ(s.set_view({{"speed", -1}}).path, "/speed");
    s.next_frame();
    const EditOutcome ok = s.set_view({{"eye_separation", 0.07}, {"stereo", "anaglyph"}, {"speed", 2.0}});
    EXPECT_EQ(ok.status, EditOutcome::Status::Applied);
    EXPECT_TRUE(ok.changed);
    const FrameState f = s.next_frame().state;  // frame 2
    EXPECT_FLOAT_EQ(f.eye_separation, 0.07f);
    EXPECT_EQ(f.stereo_mode, std::int32_t(StereoMode::Anaglyph));
    EXPECT_FLOAT_EQ(s.navigation()->speed(), 2.f);
    EXPECT_EQ(s.stereo_mode_name(), "anaglyph");
    while (!s.next_frame().stop) {
    }
  }
  SessionOptions o = small_tornado();
  o.frames.reset();
  o.input.playback = recording;
  o.timestep = 1.0 / 60.0;
  Session s(std::move(o), display, transport);
  std::vector<FrameState> played;
  for (SessionFrame f = s.next_frame(); !f.stop; f = s.next_frame()) played.push_back(f.state);
  ASSERT_EQ(played.size(), 6u);  // as many as recorded: the recording ends with its last frame
  EXPECT_EQ(played[1].stereo_mode, -1);
  EXPECT_EQ(played[2].stereo_mode, std::int32_t(StereoMode::Anaglyph));  // on the frame it was set
  EXPECT_FLOAT_EQ(played[2].eye_separation, 0.07f);
}

// The console's Record button: a recording started while the session runs (after edits, a
// view setting, a rebuild and the demo turning) plays back the same frames from where it
// started, though the command line names another scene.
TEST(Session, ARecordingStartedMidSessionPlaysBackTheSameFrames) {
  const Display display = load_display(kDesktop);
  LocalTransport transport;
  const std::string recording = std::string(FC_TEST_SCRATCH_DIR) + "/mid_session.jsonl";
  std::filesystem::remove(recording);
  struct Drawn {
    FrameState state;
    SceneSpec spec, built;
    std::size_t triangles;
  };
  auto drawn = [](const Session& s, const SessionFrame& f) { return Drawn{f.state, s.spec(), s.built_spec(), triangle_count(*f.scene)}; };
  std::vector<Drawn> live;
  {
    SessionOptions o = small_tornado();
    o.frames = 30;
    o.timestep = 1.0 / 60.0;
    Session s(std::move(o), display, transport);
    EXPECT_EQ(s.start_recording(""), "no file named to record into");
    EXPECT_NE(s.start_recording("/proc/no/such/folder/r.jsonl"), "");
    EXPECT_FALSE(s.recording());
    for (std::uint64_t frame = 0; frame < 25; ++frame) {
      SessionInput in;
      if (frame == 3) s.edit({{"render", {{"colormap", "magma"}}}});
      if (frame == 5) s.edit({{"seeding", {{"count", 40}}}}), s.wait_for_rebuild();
      if (frame == 8) s.set_view({{"eye_separation", 0.07}});
      if (frame == 10) {
        EXPECT_EQ(s.start_recording(recording), "");
        EXPECT_EQ(s.start_recording(recording), "already recording to " + recording);
        ASSERT_TRUE(s.recording());
        EXPECT_EQ(s.recording()->from_frame, 10u);
      }
      if (frame >= 12 && frame <= 14) in.desktop.keys = kKeyLeft | kKeyTurnLeft;
      if (frame == 15) s.edit({{"render", {{"alpha", 0.5}}}});
      if (frame == 16) s.edit({{"seeding", {{"count", 50}}}}), s.wait_for_rebuild();
      if (frame == 18) s.set_view({{"stereo", "anaglyph"}});
      if (frame == 21) {
        EXPECT_GT(s.recording()->events, 5u);
        s.stop_recording();
        EXPECT_FALSE(s.recording());
      }
      const SessionFrame f = s.next_frame(in);
      ASSERT_FALSE(f.stop);
      if (frame >= 10 && frame <= 20) live.push_back(drawn(s, f));
    }
  }
  ASSERT_EQ(live.size(), 11u);
  EXPECT_NE(live[0].state.room_from_world, live[5].state.room_from_world);  // the keys moved it
  EXPECT_NE(live[5].triangles, live[8].triangles);  // the reseed was drawn
  SessionOptions o = small_tornado();
  o.spec.seeding.count = 7;  // not the recording's: its own scene is played
  o.frames.reset();
  o.input.playback = recording;
  o.timestep = 1.0 / 60.0;
  Session s(std::move(o), display, transport);
  std::vector<Drawn> played;
  for (SessionFrame f = s.next_frame(); !f.stop; f = s.next_frame()) played.push_back(drawn(s, f));
  ASSERT_EQ(played.size(), live.size());
  for (std::size_t i = 0; i < live.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(live[i].state.frame));
    const FrameState &a = live[i].state, &b = played[i].state;
    EXPECT_EQ(a.frame, b.frame);
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.phase, b.phase);
    EXPECT_EQ(a.room_from_world, b.room_from_world);
    EXPECT_EQ(a.head_position, b.head_position);
    EXPECT_EQ(a.eye_separation, b.eye_separation);
    EXPECT_EQ(a.stereo_mode, b.stereo_mode);
    EXPECT_TRUE(live[i].spec == played[i].spec);
    EXPECT_TRUE(live[i].built == played[i].built);
    EXPECT_EQ(live[i].triangles, played[i].triangles);
  }
}

TEST(Session, ARecordingsStartIsCheckedWithItsJsonPath) {
  const std::string path = std::string(FC_TEST_SCRATCH_DIR) + "/bad_start.jsonl";
  auto header_error = [&](const std::string& header) {
    {
      std::ofstream out(path);
      out << header << "\n";
    }
    try {
      read_input_recording(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string nav = R"("navigation": {"home": [1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1], "navigation": [1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1], "centre": [0,0,0], "radius": 1, "speed": 1, "mode": "orbit"})";
  EXPECT_EQ(header_error(R"({"flowcave_input_recording": 1, "start": {"frame": 3, "time": 0.05, "previous_time": 0.03, "scene": {}, )" + nav + "}}"), "no error");
  EXPECT_EQ(header_error(R"({"flowcave_input_recording": 1, "start": {"frame": -3}})"), path + ": line 1: /start/frame: missing or not a frame number");
  EXPECT_EQ(header_error(R"({"flowcave_input_recording": 1, "start": {"frame": 3, "time": 0.05, "previous_time": 0.03, "scene": {}, "navigation": {"home": [1]}}})"),
            path + ": line 1: /start/navigation/navigation: missing");
  std::string bad_mode = nav;
  bad_mode.replace(bad_mode.find("orbit"), 5, "swim");
  EXPECT_EQ(header_error(R"({"flowcave_input_recording": 1, "start": {"frame": 3, "time": 0.05, "previous_time": 0.03, "scene": {}, )" + bad_mode + "}}"),
            path + ": line 1: /start/navigation/mode: 'swim' is not a navigation mode: orbit, fly or walk");
  std::string nan_home = nav;
  nan_home.replace(nan_home.find("[1,0"), 2, "[\"x\"");
  EXPECT_EQ(header_error(R"({"flowcave_input_recording": 1, "start": {"frame": 3, "time": 0.05, "previous_time": 0.03, "scene": {}, )" + nan_home + "}}"),
            path + ": line 1: /start/navigation/home/0: must be a finite number");
  {
    std::ofstream out(path);
    out << R"({"flowcave_input_recording": 1, "start": {"frame": 3, "time": 0.05, "previous_time": 0.03, "scene": {}, )" + nav + "}}\n";
    out << R"({"frame": 2, "time": 0.0, "source": "keys", "data": "0 0 0 0 0 0 0"})" << "\n";
  }
  EXPECT_THROW(
      {
        try {
          read_input_recording(path);
        } catch (const InputError& e) {
          EXPECT_EQ(std::string(e.what()), path + ": line 2: /frame: before the recording's start, frame 3");
          throw;
        }
      },
      InputError);
  // A scene the session cannot read is refused with its path inside the recording.
  {
    std::ofstream out(path);
    out << R"({"flowcave_input_recording": 1, "start": {"frame": 3, "time": 0.05, "previous_time": 0.03, "scene": {"tracing": {"step": -1}}, )" + nav + "}}\n";
  }
  const Display display = load_display(kDesktop);
  LocalTransport transport;
  SessionOptions o = small_tornado();
  o.input.playback = path;
  try {
    Session s(std::move(o), display, transport);
    ADD_FAILURE() << "a bad scene in the recording was taken";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": line 1: /start/scene/tracing/step: must be positive");
  }
}

TEST(Session, ARebuildThatFailsLeavesTheSceneAsItWasAndSaysWhy) {
  const Display display = load_display(kDesktop);
  LocalTransport transport;
  Session s(small_tornado(), display, transport);
  const SessionFrame first = s.next_frame();
  // A filter that parses but names no attribute of these lines: only building finds out.
  EXPECT_EQ(s.edit(nlohmann::json::parse(R"({"filters": ["bogus>=1"]})")).status, EditOutcome::Status::Applied);
  const SessionFrame f = frame_after_rebuild(s);
  EXPECT_EQ(f.scene, first.scene);
  EXPECT_TRUE(s.spec().filters.empty());
  ASSERT_FALSE(s.messages().empty());
  EXPECT_NE(s.messages().back().find("bogus"), std::string::npos) << s.messages().back();
}

// An edit to a field too large for this machine is valid as a spec but refused by the field's
// memory cap when built: the session says so and draws what it drew.
TEST(Session, AnEditedFieldTooLargeForTheMachineLeavesTheSceneAsItWas) {
  const Display display = load_display(kDesktop);
  LocalTransport transport;
  Session s(small_tornado(), display, transport);
  const SessionFrame first = s.next_frame();
  setenv("FLOWCAVE_READ_LIMIT_MB", "64", 1);
  EXPECT_EQ(s.edit(nlohmann::json::parse(R"({"data": {"dims": 256}})")).status, EditOutcome::Status::Applied);
  const SessionFrame f = frame_after_rebuild(s);
  unsetenv("FLOWCAVE_READ_LIMIT_MB");
  EXPECT_EQ(f.scene, first.scene);
  EXPECT_EQ(s.spec().data.dims, glm::ivec3(16));
  ASSERT_FALSE(s.messages().empty());
  EXPECT_NE(s.messages().back().find("the tornado field of 256x256x256 samples needs 201.3 MB"), std::string::npos) << s.messages().back();
}

TEST(Session, EditsFromAScriptApplyAtTheirFrames) {
  const std::filesystem::path script = test::scratch_file("edits.jsonl", R"(# a render-only edit, then a refused one, then a filter
{"frame": 2, "patch": {"render": {"colormap": "magma"}}}
{"frame": 3, "patch": {"render": {"colormap": "jet"}}}

{"frame": 4, "patch": {"filters": ["length>=1.5"]}}
)");
  const Display display = load_display(kDesktop);
  LocalTransport transport;
  SessionOptions o = small_tornado();
  o.edits = script.string();
  o.frames = 6;
  Session s(std::move(o), display, transport);
  std::vector<std::uint64_t> styles, scenes;
  for (;;) {
    const SessionFrame f = s.next_frame();
    if (f.stop) break;
    styles.push_back(f.state.style_version);
    scenes.push_back(f.state.scene_version);
    if (f.state.frame == 4) s.wait_for_rebuild();
  }
  // The filter's scene is drawn in the frame its edit applied at when the worker is that quick
  // (a new style comes with it), else in the next.
  ASSERT_EQ(styles.size(), 6u);
  EXPECT_EQ(std::vector<std::uint64_t>(styles.begin(), styles.begin() + 4), (std::vector<std::uint64_t>{1, 1, 2, 2}));
  EXPECT_EQ(styles[5], 4u);
  EXPECT_EQ(std::vector<std::uint64_t>(scenes.begin(), scenes.begin() + 4), (std::vector<std::uint64_t>{1, 1, 1, 1}));
  EXPECT_EQ(scenes[5], 2u);
  EXPECT_EQ(scenes[4] == 2u, styles[4] == 4u);
  ASSERT_EQ(s.messages().size(), 1u);
  EXPECT_NE(s.messages()[0].find("edits.jsonl:3: edit refused: /render/colormap"), std::string::npos) << s.messages()[0];
}

TEST(Session, EditScriptsAreCheckedUpFront) {
  for (const auto& [text, fragment] : std::vector<std::pair<std::string, std::string>>{
           {"{\"frame\": 1}\n", "edits.jsonl:1: /patch: missing"},
           {"{\"patch\": {}}\n", "edits.jsonl:1: /frame: missing"},
           {"{\"frame\": -1, \"patch\": {}}\n", "/frame: missing, or not a frame number"},
           {"{\"frame\": 1, \"patch\": [1]}\n", "/patch: missing, or not an object"},
           {"\n{\"frame\": 3, \"patch\": {}}\n{\"frame\": 2, \"patch\": {}}\n", "edits.jsonl:3: /frame: 2 comes after frame 3"},
           {"{\"frame\": 1, \"patch\": {}, \"when\": 2}\n", "/when: unknown key"},
           {"{\"frame\": 1, \"patch\": {\n", "edits.jsonl:1: not JSON"}}) {
    SCOPED_TRACE(text);
    const std::filesystem::path p = test::scratch_file("edits.jsonl", text);
    try {
      read_edit_script(p);
      FAIL() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
}

// A TCP client of the control port.
class Client {
 public:
  explicit Client(int port) {
    fd_ = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(std::uint16_t(port));
    inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    connected_ = connect(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0;
  }
  ~Client() { close(); }
  bool connected() const { return connected_; }
  void send_text(const std::string& s) { ASSERT_EQ(::send(fd_, s.data(), s.size(), MSG_NOSIGNAL), ssize_t(s.size())); }
  void finish_sending() { shutdown(fd_, SHUT_WR); }  // as nc does at the end of its input
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  // The next line, while `pump` runs the session's frames (at most 5 s).
  template <class Pump>
  std::string line(Pump pump) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (std::chrono::steady_clock::now() < until) {
      if (const std::size_t nl = in_.find('\n'); nl != std::string::npos) {
        std::string l = in_.substr(0, nl);
        in_.erase(0, nl + 1);
        return l;
      }
      pump();
      char b[4096];
      const ssize_t n = recv(fd_, b, sizeof b, MSG_DONTWAIT);
      if (n > 0) in_.append(b, std::size_t(n));
      else std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return "(no line in 5 s)";
  }

 private:
  int fd_ = -1;
  bool connected_ = false;
  std::string in_;
};

TEST(Session, TheControlPortAnswersEveryLineAndNeverEndsTheSession) {
  const Display display = load_display(kDesktop);
  LocalTransport transport;
  SessionOptions o = small_tornado();
  o.control_port = 0;
  Session s(std::move(o), display, transport);
  ASSERT_GT(s.control_port(), 0);
  auto pump = [&] { s.next_frame(); };
  Client c(s.control_port());
  ASSERT_TRUE(c.connected());
  c.send_text("{\"render\":{\"colormap\":\"magma\"}}\n");
  nlohmann::json r = nlohmann::json::parse(c.line(pump));
  EXPECT_EQ(r["status"], "applied");
  EXPECT_EQ(r["rebuild"], false);
  EXPECT_EQ(r["style_version"], 2);
  EXPECT_EQ(s.spec().render.material.colormap, "magma");
  c.send_text("this is not json\n");
  r = nlohmann::json::parse(c.line(pump));
  EXPECT_EQ(r["status"], "error");
  c.send_text("{\"render\":{\"alpha\":7}}\r\n");
  r = nlohmann::json::parse(c.line(pump));
  EXPECT_EQ(r["status"], "refused");
  EXPECT_EQ(r["path"], "/render/alpha");
  c.send_text(std::string(ControlPort::kMaxLineBytes + 10, 'x') + "\n");
  r = nlohmann::json::parse(c.line(pump));
  EXPECT_EQ(r["status"], "error");
  EXPECT_NE(r["error"].get<std::string>().find("at most"), std::string::npos);
  // A geometry edit: the reply, then the event of its scene when every channel draws it.
  c.send_text("{\"filters\":[\"length>=1.5\"]}\n");
  r = nlohmann::json::parse(c.line(pump));
  EXPECT_EQ(r["status"], "applied");
  EXPECT_EQ(r["rebuild"], true);
  for (std::string l = c.line(pump);; l = c.line(pump)) {
    ASSERT_NE(l, "(no line in 5 s)");
    r = nlohmann::json::parse(l);
    if (r.value("event", "") == "scene") break;
  }
  EXPECT_EQ(r["scene_version"], 2);
  // A client that leaves mid-line changes nothing.
  const SceneSpec before = s.spec();
  {
    Client half(s.control_port());
    half.send_text("{\"render\":{\"colormap\":\"grey\"");
    for (int i = 0; i < 5; ++i) s.next_frame();
  }
  for (int i = 0; i < 5; ++i) s.next_frame();
  EXPECT_EQ(s.spec(), before);
  // The session goes on and answers the next client.
  Client again(s.control_port());
  again.send_text("{\"render\":{\"colormap\":\"coolwarm\"}}\n");
  EXPECT_EQ(nlohmann::json::parse(again.line(pump))["status"], "applied");
  // A client that is done sending still gets its replies.
  Client last(s.control_port());
  last.send_text("{\"render\":{\"colormap\":\"viridis\"}}\n");
  last.finish_sending();
  EXPECT_EQ(nlohmann::json::parse(last.line(pump))["status"], "applied");
}

TEST(Session, TheControlPortTakesABoundedNumberOfClients) {
  ControlPort port("127.0.0.1", 0, 2);
  Client a(port.port()), b(port.port()), c(port.port());
  ASSERT_TRUE(a.connected() && b.connected() && c.connected());
  const std::string line = c.line([&] { port.poll(); });
  EXPECT_NE(line.find("too many clients (at most 2)"), std::string::npos) << line;
  EXPECT_EQ(port.clients(), 2u);
  EXPECT_THROW(ControlPort("300.0.0.1", 0), std::runtime_error);
  EXPECT_THROW(ControlPort("127.0.0.1", 70000), std::runtime_error);
}

}  // namespace
}  // namespace fc
