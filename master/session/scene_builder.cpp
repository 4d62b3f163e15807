#include "master/session/scene_builder.h"

#include <cstdio>
#include <exception>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#include <utility>

namespace fc {

SceneBuilder::SceneBuilder(std::shared_ptr<ScenePipeline> pipeline, BackendOptions backend, bool quiet, bool ordered)
    : pipeline_(std::move(pipeline)), backend_(backend), quiet_(quiet), ordered_(ordered) {
  runs_ = pipeline_->runs();
  first_version_ = pipeline_->last_version();
  thread_ = std::thread([this] { run(); });
}

SceneBuilder::~SceneBuilder() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    cancel_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

std::uint64_t SceneBuilder::request(const SceneSpec& spec) {
  std::uint64_t n = 0;
  {
    std::unique_lock lock(mutex_);
    if (ordered_) idle_.wait(lock, [&] { return !running_ && !pending_; });
    n = ++requests_;
    pending_.emplace(n, spec);
    if (running_) cancel_ = true;  // superseded: stop at the next stage boundary
  }
  wake_.notify_all();
  return n;
}

void SceneBuilder::run() {
  // Linux gives each thread its own nice value, and threads inherit their creator's: the pool's
  // workers, made here, run at this one's.
  setpriority(PRIO_PROCESS, pid_t(syscall(SYS_gettid)), 10);
  // The session's first build opened the same kind of backend, so this one opens too (should
  // the device be gone by now, the rebuilds run on the CPU rather than end the session); its
  // device buffers stay for every rebuild.
  const Backend backend = [&] {
    try {
      return Backend::create(backend_);
    } catch (const CudaError& e) {
      std::fprintf(stderr, "flowcave: %s; rebuilds run on the CPU\n", e.what());
      return Backend::create({BackendChoice::Cpu, backend_.threads});
    }
  }();
  for (;;) {
    std::pair<std::uint64_t, SceneSpec> job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || pending_; });
      if (stop_) return;
      job = std::move(*pending_);
      pending_.reset();
      running_ = true;
      cancel_ = false;
    }
    const std::uint64_t request = job.first;
    BuildHooks hooks;
    hooks.cancel = &cancel_;
    hooks.quiet = quiet_;
    hooks.progress = [this, request](const char* stage, std::int64_t done, std::int64_t total) {
      std::lock_guard lock(mutex_);
      if (!progress_.empty() && progress_.back().request == request && progress_.back().stage == stage) progress_.back().done = done, progress_.back().total = total;
      else progress_.push_back({request, stage, done, total});
    };
    Result r;
    r.request = request;
    r.spec = std::move(job.second);
    // Request r's scene is numbered first_version_ + r, whether or not the superseded requests
    // before it got as far as numbering theirs (that depends on how fast they ran): a session
    // played back swaps the scene versions it recorded.
    pipeline_->start_versions_after(first_version_ + request - 1);
    try {
      r.scene = pipeline_->build(r.spec, backend, hooks);
      r.lines = pipeline_->lines();
      r.line_attributes = pipeline_->traced_line_attributes();
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    {
      std::lock_guard lock(mutex_);
      running_ = false;
      runs_ = pipeline_->runs();
      times_ = pipeline_->last_times();
      // A cancelled build gives nothing; the newer request is pending.
      if ((r.scene || !r.error.empty()) && r.request > cancelled_through_) {
        if (ordered_) finished_.insert_or_assign(r.request, std::move(r));
        else done_ = std::move(r);
      }
    }
    idle_.notify_all();
  }
}

void SceneBuilder::cancel() {
  std::lock_guard lock(mutex_);
  pending_.reset();
  if (running_) cancel_ = true;
  cancelled_through_ = requests_;
  done_.reset();
  finished_.clear();
}

std::optional<SceneBuilder::Result> SceneBuilder::take() {
  std::lock_guard lock(mutex_);
  if (ordered_) {
    if (finished_.empty()) return std::nullopt;
    Result r = std::move(std::prev(finished_.end())->second);
    finished_.clear();
    return r;
  }
  std::optional<Result> r = std::move(done_);
  done_.reset();
  if (r && r->request <= cancelled_through_) return std::nullopt;
  // A result older than a pending request is superseded: dropped.
  if (r && pending_ && r->request < pending_->first) return std::nullopt;
  return r;
}

std::optional<SceneBuilder::Result> SceneBuilder::take(std::uint64_t request) {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return finished_.count(request) || (!running_ && !pending_); });
  const auto it = finished_.find(request);
  if (it == finished_.end()) return std::nullopt;
  Result r = std::move(it->second);
  finished_.erase(finished_.begin(), std::next(it));
  return r;
}

void SceneBuilder::wait_idle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return !running_ && !pending_; });
}

bool SceneBuilder::wait_idle_for(double seconds) {
  std::unique_lock lock(mutex_);
  return idle_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return !running_ && !pending_; });
}

bool SceneBuilder::busy() const {
  std::lock_guard lock(mutex_);
  return running_ || pending_;
}

std::vector<BuildProgress> SceneBuilder::take_progress() {
  std::lock_guard lock(mutex_);
  return std::exchange(progress_, {});
}

ScenePipeline::StageTimes SceneBuilder::last_times() const {
  std::lock_guard lock(mutex_);
  return times_;
}

ScenePipeline::Runs SceneBuilder::runs() const {
  std::lock_guard lock(mutex_);
  return runs_;
}

}  // namespace fc
