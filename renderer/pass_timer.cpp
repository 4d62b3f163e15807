#include "renderer/pass_timer.h"

#include <utility>

namespace fc {

void PassTimer::begin() {
  if (!free_.empty()) {
    current_ = std::move(free_.back());
    free_.pop_back();
  } else {
    for (GlQuery& q : current_) q = GlQuery::create_query(GL_TIMESTAMP);
  }
  glQueryCounter(current_[0].get(), GL_TIMESTAMP);
  open_ = true;
}

void PassTimer::mark(int boundary) {
  if (!open_ || boundary < 1 || boundary > 3) return;
  glQueryCounter(current_[std::size_t(boundary)].get(), GL_TIMESTAMP);
  if (boundary == 3) {
    pending_.push_back(std::move(current_));
    open_ = false;
    if (pending_.size() > 32) pending_.pop_front();  // a GPU that never answers keeps a bounded queue
  }
}

PassTimes PassTimer::take() {
  while (!pending_.empty()) {
    Stamps& s = pending_.front();
    GLint ready = 0;
    glGetQueryObjectiv(s[3].get(), GL_QUERY_RESULT_AVAILABLE, &ready);
    if (!ready) break;
    GLuint64 t[4];
    for (std::size_t k = 0; k < 4; ++k) glGetQueryObjectui64v(s[k].get(), GL_QUERY_RESULT, &t[k]);
    done_.opaque_ms += double(t[1] - t[0]) * 1e-6;
    done_.outlines_ms += double(t[2] - t[1]) * 1e-6;
    done_.transparent_ms += double(t[3] - t[2]) * 1e-6;
    done_.total_ms += double(t[3] - t[0]) * 1e-6;
    ++done_.draws;
    free_.push_back(std::move(s));
    pending_.pop_front();
  }
  return std::exchange(done_, PassTimes{});
}

}  // namespace fc
