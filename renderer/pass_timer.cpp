#include "renderer/pass_timer.h"

namespace fc {

namespace {
// Draws whose results never come (a GPU that stopped answering) are dropped past this many.
constexpr std::size_t kMaxPendingDraws = 32;
}  // namespace

const char* pass_name(Pass p) {
  static constexpr std::array<const char*, kPassCount> names = {"planes",  "halos",   "opaque",    "lines",   "outlines", "volume",
                                                               "moments", "resolve", "composite", "blended", "peeling"};
  return names[std::size_t(p)];
}

std::vector<std::pair<std::string, double>> ran_passes(const PassTimes& t, bool per_draw) {
  std::vector<std::pair<std::string, double>> out;
  const double scale = per_draw && t.draws ? 1.0 / t.draws : 1.0;
  for (std::size_t i = 0; i < kPassCount; ++i)
    if (t.runs[i]) out.emplace_back(pass_name(Pass(i)), t.ms[i] * scale);
  return out;
}

void PassTimer::begin_draw() {
  if (drawing_) end_draw();
  drawing_ = true;
}

void PassTimer::begin(Pass p) {
  if (!drawing_) return;
  end();
  GlQuery q;
  if (!free_.empty()) {
    q = std::move(free_.back());
    free_.pop_back();
  } else {
    q = GlQuery::create_query(GL_TIME_ELAPSED);
  }
  glBeginQuery(GL_TIME_ELAPSED, q.get());
  current_.queries.emplace_back(p, std::move(q));
  timing_ = true;
}

void PassTimer::end() {
  if (!timing_) return;
  glEndQuery(GL_TIME_ELAPSED);
  timing_ = false;
}

void PassTimer::end_draw() {
  if (!drawing_) return;
  end();
  drawing_ = false;
  pending_.push_back(std::move(current_));
  current_ = Draw{};
  if (pending_.size() > kMaxPendingDraws) {
    for (auto& [pass, q] : pending_.front().queries) free_.push_back(std::move(q));
    pending_.pop_front();
  }
}

PassTimes PassTimer::take() {
  while (!pending_.empty()) {
    Draw& d = pending_.front();
    bool ready = true;
    for (const auto& [pass, q] : d.queries) {
      GLint available = 0;
      glGetQueryObjectiv(q.get(), GL_QUERY_RESULT_AVAILABLE, &available);
      if (!available) ready = false;
    }
    if (!ready) break;
    for (auto& [pass, q] : d.queries) {
      GLuint64 ns = 0;
      glGetQueryObjectui64v(q.get(), GL_QUERY_RESULT, &ns);
      done_.ms[std::size_t(pass)] += double(ns) * 1e-6;
      ++done_.runs[std::size_t(pass)];
      free_.push_back(std::move(q));
    }
    ++done_.draws;
    pending_.pop_front();
  }
  return std::exchange(done_, PassTimes{});
}

}  // namespace fc
