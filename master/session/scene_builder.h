#pragma once
// The master's worker thread for geometry edits: rebuilds the scene of a newer spec with the
// scene pipeline while the renderers keep drawing the current version. A newer request
// supersedes the one in flight, which stops at its next stage boundary (its finished stages
// are kept, so the newer build reuses what still applies).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "config/scene_spec.h"
#include "core/line_set.h"
#include "core/scene.h"
#include "gpu/backend/backend.h"
#include "master/scene_pipeline.h"

namespace fc {

// The progress of a long stage of a rebuild (trace, attributes, ao), for a front end to show.
struct BuildProgress {
  std::uint64_t request = 0;
  std::string stage;
  std::int64_t done = 0, total = 0;
};

class SceneBuilder {
 public:
  // Takes the pipeline over (it must not be used elsewhere while the builder lives). Its
  // backend's CPU threads run at a lower priority than the renderers (nice 10), so the frames drawn while
  // it works keep most of the machine.
  //
  // Ordered (a session played back): every request is built, none is cancelled by a newer one
  // (a request waits for the build in flight), and each result is kept until it is taken by its
  // number, so that the frames a recording says drew which build draw the same builds, however
  // long they take now.
  SceneBuilder(std::shared_ptr<ScenePipeline> pipeline, BackendOptions backend, bool quiet, bool ordered = false);
  ~SceneBuilder();  // cancels the build in flight and joins the thread
  SceneBuilder(const SceneBuilder&) = delete;
  SceneBuilder& operator=(const SceneBuilder&) = delete;

  // Builds `spec` next; returns the request's number. A build in flight is cancelled.
  std::uint64_t request(const SceneSpec& spec);

  struct Result {
    std::uint64_t request = 0;
    SceneSpec spec;
    std::shared_ptr<const Scene> scene;     // null when the build failed
    std::shared_ptr<const LineSet> lines;   // what its meshes were made from
    std::shared_ptr<const std::vector<Attribute>> line_attributes;  // of the traced lines, unfiltered
    std::string error;                      // why it failed
  };
  // Drops the pending request and stops the one in flight at its next stage boundary; no
  // result of a request made so far is given (the scene drawn stays).
  void cancel();
  // The newest finished build not taken yet (older ones were superseded), if any.
  std::optional<Result> take();
  // Ordered: request `request`'s build, once it is done (those before it are dropped); none when
  // no such request is made or built by the time the builder is idle.
  std::optional<Result> take(std::uint64_t request);
  // Waits until no build is pending or running (playback: a rebuilt scene drawn on its frame).
  void wait_idle();
  // The same, for at most `seconds`; whether it is idle.
  bool wait_idle_for(double seconds);
  bool busy() const;
  std::vector<BuildProgress> take_progress();
  ScenePipeline::Runs runs() const;  // of the builds finished so far
  ScenePipeline::StageTimes last_times() const;  // of the last build finished

 private:
  void run();
  std::shared_ptr<ScenePipeline> pipeline_;
  BackendOptions backend_;
  bool quiet_, ordered_;
  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::optional<std::pair<std::uint64_t, SceneSpec>> pending_;
  bool running_ = false, stop_ = false;
  std::atomic<bool> cancel_{false};
  std::uint64_t requests_ = 0, cancelled_through_ = 0;
  std::uint64_t first_version_ = 0;  // the pipeline's last version when the builder took it over
  std::optional<Result> done_;
  std::map<std::uint64_t, Result> finished_;  // ordered: by request
  std::vector<BuildProgress> progress_;
  ScenePipeline::Runs runs_;
  ScenePipeline::StageTimes times_;
  std::thread thread_;
};

}  // namespace fc
