#pragma once
// The command-line options of a session's edit sources (master/session/session.h), shared by
// `run` and `render`: an edits file and the control port.
#include <string>

#include <CLI/CLI.hpp>

#include "master/session/session.h"

namespace fc {

struct EditOptions {
  std::string edits;  // an edits file
  int control = -1;   // the control port; -1: none, 0: a free one
  std::string control_bind = "127.0.0.1";
  bool wait = false;  // every frame waits for the rebuild in flight
};

inline void add_edit_options(CLI::App& app, EditOptions& e) {
  app.add_option("--edits", e.edits, "edits of the running scene: JSON lines {\"frame\": N, \"patch\": {...}} (merge patches on the scene)");
  app.add_option("--control", e.control, "listen for edits on this TCP port (0: a free one): one JSON merge patch per line, one reply line each")
      ->check(CLI::Range(0, 65535));
  app.add_option("--control-bind", e.control_bind, "the address the control port listens on (127.0.0.1: this machine only)")->capture_default_str();
  app.add_flag("--wait-for-rebuilds", e.wait, "every frame waits for the rebuild in flight: a geometry edit is drawn on the frame it is applied (scripted captures, tests)");
}

inline void apply_edit_options(const EditOptions& e, SessionOptions& o) {
  o.edits = e.edits;
  o.control_port = e.control;
  o.control_bind = e.control_bind;
  o.wait_for_rebuilds = e.wait;
}

}  // namespace fc
