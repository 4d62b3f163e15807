#pragma once
// The headless GL context for render tests. Where none can be made the test is skipped with
// the reason, except under CI (CI=true), where Mesa llvmpipe is always installed: there a
// render test that cannot run fails (STYLE.md: a skipped render test proves nothing).
#include <cstdlib>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "renderer/gl/headless_context.h"

namespace fc::test {

inline HeadlessContext* headless_gl() {
  static std::unique_ptr<HeadlessContext> context;
  static std::string error;
  if (!context && error.empty()) {
    try {
      context = HeadlessContext::create();
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  if (context) context->make_current();
  return context.get();
}

inline bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

}  // namespace fc::test

#define FC_REQUIRE_GL()                                                                  \
  do {                                                                                   \
    if (!fc::test::headless_gl()) {                                                      \
      if (fc::test::in_ci()) FAIL() << "no headless OpenGL 4.5 context under CI";      \
      GTEST_SKIP() << "no headless OpenGL 4.5 context on this machine";                \
    }                                                                                    \
  } while (0)
